#!/usr/bin/env bash
# wcefuse builds and runs without Verilator: configures build-noverilator with -DWF_WITH_VERILATOR=OFF,
# builds only the wcefuse target (cheap with ccache after the default build), and checks that the RTL
# commands (cosim, vectors --corners, localize/bench/system --arith rtl) say what is missing while the rest works.
set -euo pipefail
cd "$(dirname "$0")/../.."
dir=${WF_NO_VERILATOR_BUILD:-build-noverilator}
jobs=${WF_JOBS:-$(nproc)}
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake --preset default -B "$dir" -DWF_WITH_VERILATOR=OFF -DWF_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
cmake --build "$dir" -j "$jobs" --target wcefuse > /dev/null
bin=$dir/bin/wcefuse
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Each RTL command must fail, naming what is missing.
expect_missing() {
  if "$@" > "$tmp/out" 2>&1; then
    echo "20-no-verilator: '$*' succeeded without the RTL" >&2
    exit 1
  fi
  grep -q "built without the verilated RTL" "$tmp/out" || {
    echo "20-no-verilator: '$*' did not say what is missing:" >&2
    cat "$tmp/out" >&2
    exit 1
  }
}
"$bin" simulate golden/scenarios/speed_70mm_s.toml -o "$tmp/run" -q
expect_missing "$bin" cosim golden/traces/corners.csv
expect_missing "$bin" localize "$tmp/run" --method magnetofuse --arith rtl
expect_missing "$bin" system golden/scenarios/speed_70mm_s.toml -o "$tmp/sys" --arith rtl
expect_missing "$bin" vectors --corners -o "$tmp/vec"
expect_missing "$bin" bench thesis --arith rtl -o "$tmp/bench" --results "" --no-plots
# ... and the rest runs: the fixed-point chip, in localize and in the system model.
"$bin" localize "$tmp/run" --method odometry-mag --arith fixed -q > /dev/null
"$bin" system golden/scenarios/speed_70mm_s.toml -o "$tmp/sys" --arith fixed -q
test -s "$tmp/sys/track_magnetofuse_system.csv"
echo "20-no-verilator: wcefuse builds and runs with WF_WITH_VERILATOR=OFF; cosim and localize/bench/system --arith rtl say what is missing"
