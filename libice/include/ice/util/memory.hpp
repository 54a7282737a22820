// How much memory the machine has, and sizes as messages print them: for
// refusing a mesh or a run that cannot fit before it starts to grow.
#pragma once
#include <unistd.h>

#include <cstdio>
#include <string>

namespace ice {

// Physical memory of the machine [bytes]; 0 if unknown.
inline double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

// "1.5 TB", "820 MB" (decimal units, three significant digits).
inline std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 5) bytes /= 1000.0, ++u;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
  return buf;
}

}  // namespace ice
