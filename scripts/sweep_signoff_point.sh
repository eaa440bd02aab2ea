#!/usr/bin/env bash
# sweep_signoff_point.sh [DIR]: the sign-off check of docs/sweep.md ("Sign-off"). Runs
# study/signoff_point.toml (the chip's formats, one point, measures added_error and signoff), which runs
# the gate-level flow (scripts/syn/signoff.sh) once for the set as a job of the local runner, then checks
# that the row carries the sign-off with 0 gate-level mismatches and an energy per sample, and that a
# rerun runs nothing and gives the same table byte for byte. Run from the repository root after
# building (build/bin/wcefuse). Too long for ctest: the flow takes minutes here. SIGNOFF_ACTIVITY="A B"
# writes a copy of the manifest with signoff_activity set (the cheaper variant: SIGNOFF_ACTIVITY=tracks_3d_1).
set -euo pipefail
dir=${1:-out/sweep-signoff}
wcefuse=${WCEFUSE:-build/bin/wcefuse}
jobs=${JOBS:-2}
manifest=study/signoff_point.toml
if [ -n "${SIGNOFF_ACTIVITY:-}" ]; then
  mkdir -p "$dir"
  list=$(printf '"%s", ' $SIGNOFF_ACTIVITY)
  sed "s|^measure = .*|&\nsignoff_activity = [${list%, }]|" "$manifest" > "$dir/manifest.toml"
  # Scenario names resolve under golden/scenarios of the working directory, not the manifest's folder.
  manifest=$dir/manifest.toml
fi

time "$wcefuse" sweep "$manifest" -o "$dir" --jobs "$jobs"
csv="$dir/sweep.csv"
cat "$csv"
rows=$(tail -n +2 "$csv")
[ "$(grep -c '' <<<"$rows")" -eq 1 ] || { echo "expected 1 row" >&2; exit 1; }
grep -Eq '^chip,speed_70mm_s,.*,met,[0-9]+\.[0-9],[0-9]+\.[0-9]{3},[0-9]+\.[0-9]{4},0$' <<<"$rows" ||
  { echo "the row has no sign-off with 0 mismatches and an energy" >&2; exit 1; }
grep -h '"flow_seconds"\|"flow_steps_reused"' "$dir"/signoff/*/signoff.json || true
cp "$csv" "$dir/first.csv"
out=$("$wcefuse" sweep "$manifest" -o "$dir" --jobs "$jobs" 2>&1)
grep -q '1 points, 0 to run' <<<"$out" || { echo "rerun ran points: $out" >&2; exit 1; }
grep -q '1 sign-offs, 0 to run' <<<"$out" || { echo "rerun ran the sign-off: $out" >&2; exit 1; }
cmp "$csv" "$dir/first.csv"
echo "sweep_signoff_point: ok"
