#!/usr/bin/env bash
# test_study_page OUT_DIR: the committed docs/tradeoff.md is what scripts/plot/tradeoff_study.sh writes from
# the committed study results and findings (so neither was edited alone); run from the repository root.
set -euo pipefail
out=$1
rm -rf "$out"
mkdir -p "$out"
bash scripts/plot/tradeoff_study.sh "$out/tradeoff.md" > /dev/null
if ! cmp -s "$out/tradeoff.md" docs/tradeoff.md; then
  diff -u docs/tradeoff.md "$out/tradeoff.md" | head -40
  echo "test_study_page: docs/tradeoff.md is not what scripts/plot/tradeoff_study.sh writes (rerun it)"
  exit 1
fi
echo "test_study_page: ok"
