#!/usr/bin/env bash
# What the belt's soft-iron calibration (eq 5.10, `wcefuse calibrate`, docs/method1.md "Calibration") does
# to the magnetic error: tracks_3d_1..4 localized with `--method magnetic` and the calibration of the
# calib_rotation run (every scenario names the bench's one device, so it is the same simulated belt),
# once with the belt's S and b and once without (--no-belt-soft-iron). Twice: at the
# scenarios' own belt errors, and with the belt's gain error alone raised to 3 % (placement and axis
# errors off), where the gains are what limits the fix.
#   scripts/belt_soft_iron.sh [OUT_DIR]     (about 1 minute; needs build/bin/wcefuse)
set -euo pipefail
cd "$(dirname "$0")/.."
w=${WCEFUSE:-build/bin/wcefuse}
out=${1:-/tmp/wf-belt-soft-iron}
mkdir -p "$out"
variant() {  # scenario kind -> path of the scenario file to simulate
  if [ "$2" = default ]; then echo "golden/scenarios/$1.toml"; return; fi
  python3 - "$1" "$out/$1_gain3.toml" <<'PY'
import sys
text = open(f"golden/scenarios/{sys.argv[1]}.toml").read()
keys = "gain_error = 0.03\nposition_error_m = 0.0\nmisalignment_deg = 0.0\n"
text = text.replace("[sensors.belt]\n", "[sensors.belt]\n" + keys, 1) if "[sensors.belt]\n" in text else text + "\n[sensors.belt]\n" + keys
open(sys.argv[2], "w").write(text)
PY
  echo "$out/$1_gain3.toml"
}
echo "| belt errors | scenario | magnetic error mean mm, with belt S, b | without | change |"
echo "|---|---|---|---|---|"
for kind in default gain3; do
  for k in 1 2 3 4; do
    s=tracks_3d_$k
    d=$out/$kind/$s
    "$w" simulate "$(variant calib_rotation $kind)" -o "$d/cal" --force -q
    "$w" simulate "$(variant $s $kind)" -o "$d/run" --force -q
    "$w" calibrate "$d/cal" -o "$d/with.toml" > "$d/calibrate.log"
    "$w" calibrate "$d/cal" -o "$d/without.toml" --no-belt-soft-iron > /dev/null
    for c in with without; do
      "$w" localize "$d/run" --method magnetic --calibration "$d/$c.toml" -o "$d/run/track_magnetic_float.csv" -q > /dev/null
      "$w" evaluate "$d/run" "$d/run/track_magnetic_float.csv" --report "$d/$c.json" > /dev/null
    done
    python3 - "$d" "$kind" "$s" <<'PY'
import json, sys
d, kind, s = sys.argv[1:]
e = {c: json.load(open(f"{d}/{c}.json"))["tracks"][0]["error_lumen"]["mean_mm"] for c in ("with", "without")}
label = "the scenario's (gain 1 %, placement 1 mm, axes 1°)" if kind == "default" else "gain 3 % alone"
print(f"| {label} | {s} | {e['with']:.3f} | {e['without']:.3f} | {100 * (e['with'] / e['without'] - 1):+.1f} % |")
PY
  done
done
