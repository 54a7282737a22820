// Named cell sets: cells whose centroid satisfies a small predicate
// language (documented at select_cells in ice/mesh.hpp).
#include <cmath>
#include <functional>
#include <string>

#include "ice/mesh.hpp"

namespace ice {

namespace {

struct Clause {
  enum Kind { all, boundary, interior, compare } kind = all;
  char var = 'x';
  std::string op;
  double value = 0.0;
};

std::vector<Clause> parse(const std::string& predicate) {
  std::string s;
  for (char c : predicate)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  for (size_t k; (k = s.find("&&")) != std::string::npos;) s.replace(k, 2, "&");
  if (s.empty()) throw Error("empty region predicate");
  std::vector<Clause> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t end = std::min(s.find('&', start), s.size());
    const std::string c = s.substr(start, end - start);
    const std::string where = "region predicate '" + predicate + "': ";
    if (c.empty()) throw Error(where + "empty clause");
    Clause cl;
    if (c == "all") cl.kind = Clause::all;
    else if (c == "boundary") cl.kind = Clause::boundary;
    else if (c == "interior") cl.kind = Clause::interior;
    else {
      cl.kind = Clause::compare;
      cl.var = c[0];
      if (cl.var != 'x' && cl.var != 'y' && cl.var != 'r')
        throw Error(where + "'" + c + "' must start with x, y or r (or be all, boundary, interior)");
      size_t k = 1;
      while (k < c.size() && (c[k] == '<' || c[k] == '>' || c[k] == '=')) ++k;
      cl.op = c.substr(1, k - 1);
      if (cl.op != "<" && cl.op != "<=" && cl.op != ">" && cl.op != ">=")
        throw Error(where + "'" + c + "' needs one of < <= > >=");
      const std::string num = c.substr(k);
      size_t used = 0;
      try {
        cl.value = std::stod(num, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (num.empty() || used != num.size() || !std::isfinite(cl.value))
        throw Error(where + "'" + num + "' is not a number [m]");
    }
    out.push_back(cl);
    start = end + 1;
  }
  return out;
}

}  // namespace

namespace mesh_detail {
void check_predicate(const std::string& predicate) { parse(predicate); }
}  // namespace mesh_detail

std::vector<int> select_cells(const SheetMesh& mesh, const std::string& predicate) {
  const auto clauses = parse(predicate);
  std::vector<int> out;
  for (int i = 0; i < mesh.cell_count(); ++i) {
    const Vec2 c = mesh.cell_centroid(i);
    const bool boundary = i < static_cast<int>(mesh.on_boundary.size()) && mesh.on_boundary[static_cast<size_t>(i)];
    bool ok = true;
    for (const auto& cl : clauses) {
      switch (cl.kind) {
        case Clause::all: break;
        case Clause::boundary: ok = ok && boundary; break;
        case Clause::interior: ok = ok && !boundary; break;
        case Clause::compare: {
          const double v = cl.var == 'x' ? c.x() : cl.var == 'y' ? c.y() : c.norm();
          if (cl.op == "<") ok = ok && v < cl.value;
          else if (cl.op == "<=") ok = ok && v <= cl.value;
          else if (cl.op == ">") ok = ok && v > cl.value;
          else ok = ok && v >= cl.value;
        }
      }
    }
    if (ok) out.push_back(i);
  }
  return out;
}

}  // namespace ice
