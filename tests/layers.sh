#!/usr/bin/env bash
# Checks that the include graph runs one way (docs/architecture.md): every
# #include "..." in libice, librender and apps names a file of its own
# module or of a module in a lower layer. Prints each include that breaks
# it and exits 1 if any does. Usage: tests/layers.sh [repository root]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"

# Layer of each module: a module may include its own files and those of
# lower layers only (modules in one layer do not include each other).
declare -A rank=([util]=0 [geometry]=1 [mesh]=2 [model]=3 [contact]=4 [physics]=5 [step]=6 [io]=6
                 [scene]=7 [analysis]=7 [run]=8 [render]=8 [apps]=9)
# The module each public header (libice/include/ice/) belongs to.
declare -A owner=([types.hpp]=util [version.hpp]=util [util/atomic_file.hpp]=util [util/h5.hpp]=util [util/format.hpp]=util [util/memory.hpp]=util
                  [geometry.hpp]=geometry [mesh.hpp]=mesh
                  [model.hpp]=model [state.hpp]=model [structures.hpp]=model [workspace.hpp]=model
                  [contact_workspace.hpp]=model [stage.hpp]=model
                  [contact.hpp]=contact [time_step.hpp]=physics [step.hpp]=step
                  [case.hpp]=io [checkpoint.hpp]=io [run_file.hpp]=io
                  [scene.hpp]=scene [analysis.hpp]=analysis [run_case.hpp]=run)

module_of() {  # a path in the repository -> its module
  case "$1" in
    libice/include/ice/*) echo "${owner[${1#libice/include/ice/}]:-?}" ;;
    libice/src/*/*) local r=${1#libice/src/}; echo "${r%%/*}" ;;
    libice/src/*) echo step ;;
    librender/*) echo render ;;
    apps/*) echo apps ;;
    *) echo "?" ;;
  esac
}

target_of() {  # the including file, the include's text -> the included file's path
  local from=$1 inc=$2
  if [ -f "$(dirname "$from")/$inc" ]; then echo "$(dirname "$from")/$inc"
  elif [ -f "libice/include/$inc" ]; then echo "libice/include/$inc"
  elif [ -f "libice/src/$inc" ]; then echo "libice/src/$inc"
  elif [ -f "librender/include/$inc" ]; then echo "librender/include/$inc"
  else echo ""; fi
}

bad=0 checked=0
while IFS= read -r file; do
  from=$(module_of "$file")
  while IFS= read -r inc; do
    to_path=$(target_of "$file" "$inc")
    [ -n "$to_path" ] || continue  # a system or third-party header
    to=$(module_of "$to_path")
    checked=$((checked + 1))
    if [ -z "${rank[$to]:-}" ] || [ -z "${rank[$from]:-}" ]; then
      echo "unknown module: $file -> $to_path"; bad=1
    elif [ "$to" != "$from" ] && [ "${rank[$to]}" -ge "${rank[$from]}" ]; then
      echo "upward include: $file ($from) -> $to_path ($to)"; bad=1
    fi
  done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$file")
done < <(git ls-files libice librender apps | grep -E '\.(cpp|hpp)$')
[ "$bad" = 0 ] && echo "layers: $checked includes, all one way"
exit "$bad"
