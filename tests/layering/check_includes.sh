#!/usr/bin/env bash
# The controller runs on a real robot: no file under its folders (CMakeLists.txt's CMPC_STAGES,
# passed as arguments) includes a MuJoCo, GLFW or JSON header or the sim/, scenario/ or app/ layers
# above it, and only the configuration module (src/cmpc/config) reads YAML (yaml-cpp and its
# reader, config/reader.hpp), so the stage folders keep plain structs. A file of config/ that is
# built into the simulation library (it produces the simulator's types) is named after `--sim`.
#   check_includes.sh SRC_DIR STAGE... [--sim FILE...]
set -u
src=$1; shift
stages=(); sim_files=()
while [ $# -gt 0 ]; do
  if [ "$1" = --sim ]; then shift; sim_files=("$@"); break; fi
  stages+=("$1"); shift
done
status=0
report() { echo "$1"; echo "$2"; status=1; }
for stage in "${stages[@]}"; do
  dir=$src/cmpc/$stage
  if [ ! -d "$dir" ]; then echo "CMPC_STAGES names $stage, but $dir does not exist"; status=1; continue; fi
  files=()
  for f in "$dir"/*.hpp "$dir"/*.cpp; do
    [ -e "$f" ] || continue
    skip=0; for s in "${sim_files[@]}"; do [ "$(realpath "$f")" = "$(realpath "$s")" ] && skip=1; done
    [ $skip -eq 0 ] && files+=("$f")
  done
  [ ${#files[@]} -eq 0 ] && continue
  hits=$(grep -nHE '^\s*#\s*include\s*[<"](mujoco/|GLFW/|nlohmann/)' "${files[@]}" || true)
  [ -n "$hits" ] && report "a controller folder includes a simulator, window or JSON header:" "$hits"
  hits=$(grep -nHE '^\s*#\s*include\s*"(cmpc/sim/|cmpc/scenario/|app/)' "${files[@]}" || true)
  [ -n "$hits" ] && report "a controller folder includes the simulation, scenario or app layer above it:" "$hits"
  if [ "$stage" != config ]; then
    hits=$(grep -nHE '^\s*#\s*include\s*[<"](yaml-cpp/|cmpc/config/reader\.hpp)' "${files[@]}" || true)
    [ -n "$hits" ] && report "only src/cmpc/config reads YAML; a stage folder includes yaml-cpp or the reader:" "$hits"
  fi
done
[ $status -eq 0 ] && echo "layering: ${#stages[@]} controller folders (${stages[*]}) include no MuJoCo, GLFW, JSON or simulation header, and only config/ reads YAML"
exit $status
