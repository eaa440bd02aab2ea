#!/usr/bin/env bash
# sweep_formats_point.sh [DIR]: the formats-point check of docs/sweep.md ("Formats points"). Runs
# study/formats_point.toml (the chip's formats and a set with positions at 37 bits), which
# builds wcefuse for the second set under DIR/builds/, then checks both rows and that a rerun runs and
# builds nothing and gives the same table. Run from the repository root after building (build/bin/wcefuse).
# Too long for ctest: the first build of a set takes minutes here.
set -euo pipefail
dir=${1:-out/sweep-formats}
wcefuse=${WCEFUSE:-build/bin/wcefuse}
jobs=${JOBS:-2}

time "$wcefuse" sweep study/formats_point.toml -o "$dir" --jobs "$jobs"
csv="$dir/sweep.csv"
cat "$csv"
rows=$(tail -n +2 "$csv")
[ "$(grep -c '' <<<"$rows")" -eq 2 ] || { echo "expected 2 rows" >&2; exit 1; }
grep -q '^chip,speed_70mm_s,1,magnetofuse,.*,1,solver,.*,met$' <<<"$rows" || { echo "chip row missing or failing" >&2; exit 1; }
grep -q '^pos37,speed_70mm_s,1,magnetofuse,.*,1,solver,.*,met$' <<<"$rows" || { echo "pos37 row missing or failing" >&2; exit 1; }
n_sha=$(grep -ho '"formats_sha256": "[0-9a-f]*"' "$dir"/points/*.json | sort -u | wc -l)
[ "$n_sha" -eq 2 ] || { echo "the two points do not have two formats sets" >&2; exit 1; }
cp "$csv" "$dir/first.csv"
out=$("$wcefuse" sweep study/formats_point.toml -o "$dir" --jobs "$jobs" 2>&1)
grep -q '2 points, 0 to run' <<<"$out" || { echo "rerun ran points: $out" >&2; exit 1; }
if grep -q 'building wcefuse' <<<"$out"; then echo "rerun rebuilt: $out" >&2; exit 1; fi
cmp "$csv" "$dir/first.csv"
echo "sweep_formats_point: ok"
