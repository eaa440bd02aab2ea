#!/usr/bin/env bash
# The magnetic rejection's two settings (the chip's MagReject and RecoveryPeriod registers) on every Method 1
# scenario with a usable magnetometer, over several draws, so that a default is not chosen on the disturbed
# line alone (docs/method1.md, "Magnetic disturbances along the path"; docs/config.md). Per seed N: the
# scenario simulated with --seed N --device-seed N, calibrated on calib_rotation of device N, localized with
# `--method odometry-imu` (float; the chip follows it, scripts/magnetic_disturbance.sh), heading RMS from
# `wcefuse evaluate --frame lumen --heading-after 3`. Prints one row per scenario and setting: RMS per seed.
#   scripts/magnetic_rejection_settings.sh [OUT_DIR] [SEEDS]    (SEEDS default "1 2 3"; ~20 s per seed)
set -euo pipefail
cd "$(dirname "$0")/.."
w=${WCEFUSE:-build/bin/wcefuse}
out=${1:-/tmp/wf-magnetic-rejection-settings}
seeds=${2:-1 2 3}
mkdir -p "$out"
scenarios="line_150mm line_300mm line_600mm line_600mm_disturbed peristalsis_150mm relative_motion_m1 calib_rotation"
settings=("10 5" "10 60" "5 60" "5 120" "3 60")  # magnetic_rejection_deg recovery_trigger_period_s
for n in $seeds; do
  "$w" simulate golden/scenarios/calib_rotation.toml -o "$out/cal$n" --seed "$n" --device-seed "$n" --force -q
  "$w" calibrate "$out/cal$n" -o "$out/cal$n.toml" --belt-samples 0 > /dev/null
  for s in $scenarios; do
    [ "$s" = calib_rotation ] || "$w" simulate "golden/scenarios/$s.toml" -o "$out/$s.$n" --seed "$n" --device-seed "$n" --force -q
  done
done
echo "| scenario | rejection °, recovery s | heading RMS ° per seed ($seeds) | mean |"
echo "|---|---|---|---|"
for s in $scenarios; do
  for st in "${settings[@]}"; do
    set -- $st
    printf '[ahrs]\nmagnetic_rejection_deg = %s\nrecovery_trigger_period_s = %s\n' "$1" "$2" > "$out/ahrs_$1_$2.toml"
    cells=()
    for n in $seeds; do
      d="$out/$s.$n"
      [ "$s" = calib_rotation ] && d="$out/cal$n"
      t="$d/track_$1_$2.csv"
      "$w" localize "$d" --method odometry-imu --config "$out/ahrs_$1_$2.toml" --calibration "$out/cal$n.toml" -o "$t" -q > /dev/null
      "$w" evaluate "$d" "$t" --frame lumen --heading-after 3 --report "$d/report_$1_$2.json" > /dev/null
      cells+=("$(python3 -c "import json,sys; print('%.3f' % json.load(open(sys.argv[1]))['tracks'][0]['heading_error']['rms_deg'])" "$d/report_$1_$2.json")")
    done
    mean=$(python3 -c "import sys; v=[float(x) for x in sys.argv[1:]]; print('%.3f' % (sum(v)/len(v)))" "${cells[@]}")
    echo "| $s | $1, $2 | ${cells[*]} | $mean |"
  done
done
