#!/usr/bin/env bash
# Demo step 3: co-simulate the verilated RTL lock-step against the fixed-point model on each run's chip
# trace (docs/rtl.md): every output field of every sample must be equal, bit for bit.
set -euo pipefail
: "${WF_BIN:?set by scripts/demo.sh}" "${WF_DEMO_OUT:?set by scripts/demo.sh}"
for pair in line_600mm:odometry-imu l_shape:magnetofuse; do
  run="$WF_DEMO_OUT/${pair%%:*}"
  "$WF_BIN/wcefuse" trace "$run" -o "$run/trace.csv" --method "${pair##*:}" > /dev/null
  "$WF_BIN/wcefuse" cosim "$run" | tee "$run/cosim.txt"
  grep -q '^mismatches *0$' "$run/cosim.txt" || { echo "cosim: RTL and model differ on $run" >&2; exit 1; }
done
echo "proved: the RTL equals the fixed-point model on both runs, sample for sample"
