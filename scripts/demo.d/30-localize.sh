#!/usr/bin/env bash
# Demo step 2: localize. Method 1 (IMU heading + camera odometry) on the line, in float (golden), in
# fixed point (the chip's bit-accurate model) and on the verilated RTL of the chip; Method 2 on the L track:
# magnetic only (host solver), odometry along the moment and MagnetOFuse, the last two in float, fixed
# point and RTL. The RTL tracks must equal the fixed-point tracks byte for byte (docs/rtl.md).
set -euo pipefail
: "${WF_BIN:?set by scripts/demo.sh}" "${WF_DEMO_OUT:?set by scripts/demo.sh}"
loc() { "$WF_BIN/wcefuse" localize -q "$WF_DEMO_OUT/$@"; echo "localize: $*"; }
# Odometry is relative: start it where the capsule starts (the first lumen truth sample), as the thesis's
# bench did, so that its error against the truth is the odometry's own (docs/method1.md).
line="$WF_DEMO_OUT/line_600mm"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i }
         NR == 2 { printf "[odometry]\nstart_position_mm = [%s, %s, %s]\n", $col["lumen_x_mm"], $col["lumen_y_mm"], $col["lumen_z_mm"] }' \
  "$line/truth.csv" > "$line/method1.toml"
for a in float fixed rtl; do loc line_600mm --method odometry-imu --arith "$a" --config "$line/method1.toml"; done
loc l_shape --method magnetic --arith float
for m in odometry-mag magnetofuse; do for a in float fixed rtl; do loc l_shape --method "$m" --arith "$a"; done; done
for t in line_600mm/track_odometry-imu l_shape/track_odometry-mag l_shape/track_magnetofuse; do
  cmp -s "$WF_DEMO_OUT/${t}_fixed.csv" "$WF_DEMO_OUT/${t}_rtl.csv" ||
    { echo "localize: ${t}_rtl.csv differs from ${t}_fixed.csv" >&2; exit 1; }
done
echo "proved: every method runs on the float golden model, the fixed-point chip model and the RTL;"
echo "        the RTL's tracks are byte-identical to the fixed-point model's"
