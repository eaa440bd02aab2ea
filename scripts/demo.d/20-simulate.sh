#!/usr/bin/env bash
# Demo step 1: simulate two thesis experiments on the virtual testbed (docs/testbed.md): the 60 cm line
# with the Method 1 capsule (four side-wall cameras, no magnet; Fig 4.4) and the L-shaped track with the
# Method 2 capsule (magnet, belt of nine magnetometers). The L run is simulated twice with the same seed
# to show that a run is reproducible byte for byte.
set -euo pipefail
: "${WF_BIN:?set by scripts/demo.sh}" "${WF_DEMO_OUT:?set by scripts/demo.sh}"
for scenario in line_600mm l_shape; do
  rm -rf "$WF_DEMO_OUT/$scenario"
  "$WF_BIN/wcefuse" simulate -q --force "golden/scenarios/$scenario.toml" -o "$WF_DEMO_OUT/$scenario"
  echo "simulate: $WF_DEMO_OUT/$scenario"
done
out="$WF_DEMO_OUT/l_shape"
rm -rf "$out.again"
"$WF_BIN/wcefuse" simulate -q --force golden/scenarios/l_shape.toml -o "$out.again"
for f in truth.csv belt.csv capsule.csv; do
  cmp -s "$out/$f" "$out.again/$f" || { echo "simulate: $f differs between two runs with the same seed" >&2; exit 1; }
done
rm -rf "$out.again"
echo "proved: the same scenario and seed give byte-identical run files"
