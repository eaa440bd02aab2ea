#!/usr/bin/env bash
# Demo step: simulate the thesis's L-shaped track on the virtual testbed (docs/testbed.md) into
# $WF_DEMO_OUT/l_shape, twice with the same seed, and show that the files are byte-identical.
set -euo pipefail
: "${WF_BIN:?set by scripts/demo.sh}" "${WF_DEMO_OUT:?set by scripts/demo.sh}"
out="$WF_DEMO_OUT/l_shape"
"$WF_BIN/wcefuse" simulate golden/scenarios/l_shape.toml -o "$out"
"$WF_BIN/wcefuse" simulate -q golden/scenarios/l_shape.toml -o "$out.again"
for f in truth.csv belt.csv capsule.csv; do
  cmp -s "$out/$f" "$out.again/$f" || { echo "20-simulate: $f differs between two runs with the same seed" >&2; exit 1; }
done
rm -rf "$out.again"
echo "20-simulate: $out written; a second run with the same seed gave identical files"
