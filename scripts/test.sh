#!/usr/bin/env bash
# Installs what is missing, builds, runs every test. CI (.ci/run) calls this.
#   1. scripts/setup.sh
#   2. `default` preset: configure, build, ctest (all labels but `signoff`: the gate-level sign-off,
#      docs/silicon.md, takes longer than CI may)
#   3. every scripts/checks/*.sh (lint, synthesis, cross-builds, fuzzing), in name order
#   4. `asan` preset (built without the verilated RTL): configure, build, ctest -L unit
# Environment: WF_JOBS (parallel build jobs, default: number of cores), WF_SKIP_ASAN=1 to skip step 4.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=${WF_JOBS:-$(nproc)}
bash scripts/setup.sh

# Each section's banner carries the time since the start, so a slow CI run shows where the time went.
section() { printf '\n=== %s (at %dm%02ds) ===\n' "$*" $((SECONDS / 60)) $((SECONDS % 60)); }

# ccache, shared by the build trees of this checkout (the hash ignores the build directory): the
# no-Verilator check (scripts/checks/20-no-verilator.sh) then recompiles only what its options change.
launcher=()
if command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

section "default preset: build"
cmake --preset default "${launcher[@]}"
cmake --build --preset default -j "$jobs"

section "default preset: ctest (all labels but signoff)"
ctest --preset default -j "$jobs" -LE signoff

for check in scripts/checks/*.sh; do
  [ -e "$check" ] || continue
  section "check: $(basename "$check")"
  bash "$check"
done

if [ "${WF_SKIP_ASAN:-0}" != 1 ]; then
  section "asan preset: build"
  cmake --preset asan
  cmake --build --preset asan -j "$jobs"
  section "asan preset: ctest -L unit"
  ctest --preset asan -j "$jobs"
fi

section "all tests passed"
