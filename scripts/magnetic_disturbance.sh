#!/usr/bin/env bash
# What a local magnetic disturbance does to the Method 1 heading, and what the AHRS's magnetic rejection
# does about it (docs/method1.md, "Magnetic disturbances along the path"): line_600mm and
# line_600mm_disturbed (the same run plus magnetized steel 0.2 m from mid-path), calibrated by
# `wcefuse calibrate` on calib_rotation of the same device (--device-seed 1), localized with
# `--method odometry-imu` in float and `--arith fixed` at each [ahrs] setting below, scored with
# `wcefuse evaluate --frame lumen --heading-after 3`; the rejection count is what `localize` prints.
#   scripts/magnetic_disturbance.sh [OUT_DIR]    (about 1 minute; needs build/bin/wcefuse)
set -euo pipefail
cd "$(dirname "$0")/.."
w=${WCEFUSE:-build/bin/wcefuse}
out=${1:-/tmp/wf-magnetic-disturbance}
mkdir -p "$out"
"$w" simulate golden/scenarios/calib_rotation.toml -o "$out/cal" --device-seed 1 --force -q
"$w" calibrate "$out/cal" -o "$out/calibration.toml" --belt-samples 0 > "$out/calibrate.log"
for s in line_600mm line_600mm_disturbed; do "$w" simulate "golden/scenarios/$s.toml" -o "$out/$s" --force -q; done

# label|[ahrs] keys (one per line, \n-separated)
settings=(
  "default (5°, 60 s)|"
  "rejection off|magnetic_rejection_deg = 0.0"
  "10°, 5 s (x-io Fusion's)|magnetic_rejection_deg = 10.0\nrecovery_trigger_period_s = 5.0"
  "5°, 5 s|magnetic_rejection_deg = 5.0\nrecovery_trigger_period_s = 5.0"
  "3°, 5 s|magnetic_rejection_deg = 3.0\nrecovery_trigger_period_s = 5.0"
  "10°, 20 s|magnetic_rejection_deg = 10.0\nrecovery_trigger_period_s = 20.0"
  "10°, 60 s|magnetic_rejection_deg = 10.0\nrecovery_trigger_period_s = 60.0"
  "3°, 60 s|magnetic_rejection_deg = 3.0\nrecovery_trigger_period_s = 60.0"
  "5°, 120 s|recovery_trigger_period_s = 120.0"
  "gain 0.5 (x-io Fusion's), 10°, 5 s|gain = 0.5\nmagnetic_rejection_deg = 10.0\nrecovery_trigger_period_s = 5.0"
  "gain 0.5, 5°, 60 s|gain = 0.5"
  "Kalman AHRS, 10°, 5 s|algorithm = \"kalman\"\nmagnetic_rejection_deg = 10.0\nrecovery_trigger_period_s = 5.0"
  "Kalman AHRS, 5°, 60 s|algorithm = \"kalman\""
)
echo "| [ahrs] setting | line_600mm float | line_600mm_disturbed float | ignored / forced back, s | line_600mm_disturbed fixed | ignored / forced back, s |"
echo "|---|---|---|---|---|---|"
k=0
for entry in "${settings[@]}"; do
  label=${entry%%|*}
  keys=${entry#*|}
  cfg="$out/setting$k.toml"
  printf '[ahrs]\n%b\n' "$keys" > "$cfg"
  row="| $label"
  for run in "line_600mm float" "line_600mm_disturbed float" "line_600mm_disturbed fixed"; do
    set -- $run
    d="$out/$1"
    track="$d/track_${k}_$2.csv"
    if [ "$2" = fixed ] && grep -q kalman "$cfg"; then row+=" | – | –"; continue; fi  # the chip runs the hardware AHRS
    note=$("$w" localize "$d" --method odometry-imu --arith "$2" --config "$cfg" --calibration "$out/calibration.toml" \
             -o "$track" -q | grep "magnetic rejection" || true)
    "$w" evaluate "$d" "$track" --frame lumen --heading-after 3 --report "$d/report_${k}_$2.json" > /dev/null
    row+=$(python3 - "$d/report_${k}_$2.json" "$note" "$1" <<'PY'
import json, re, sys
h = json.load(open(sys.argv[1]))["tracks"][0]["heading_error"]
cell = f" | {h['rms_deg']:.3f} / {h['max_deg']:.3f}"
if sys.argv[3] == "line_600mm_disturbed":
    m = re.search(r"\(([\d.]+) s\), forced back by the recovery trigger in \d+ \(([\d.]+) s\)", sys.argv[2])
    cell += f" | {m.group(1)} / {m.group(2)}" if m else " | –"
print(cell, end="")
PY
)
  done
  echo "$row |"
  k=$((k + 1))
done
