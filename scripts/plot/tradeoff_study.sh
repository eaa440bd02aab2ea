#!/usr/bin/env bash
# scripts/plot/tradeoff_study.sh [OUT]: the trade-off study's page, docs/tradeoff.md and its PNGs (OUT:
# another page path, its PNGs in OUT's folder / tradeoff), from the committed results of
# study/precision.toml (study/results/precision/sweep.json) and the study's findings, the text under the
# title (study/precision_findings.md). The table itself is the sweep's:
#   wcefuse sweep study/precision.toml -o study/results/precision   (runs what is missing, merges)
# test_tradeoff_page checks that the committed page is what this writes.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-docs/tradeoff.md}
commands="wcefuse sweep study/precision.toml -o study/results/precision --jobs 2   # runs what is missing (nothing now), merges the table
/usr/bin/python3 scripts/study_by_set.py study/precision.toml -o study/results/precision --jobs 2   # the same, one set at a time (how it ran, across sessions)
bash scripts/plot/tradeoff_study.sh   # this page, from study/results/precision and study/precision_findings.md"
exec /usr/bin/python3 scripts/plot/tradeoff.py study/results/precision --out "$out" \
  --title "Power / precision trade-off — the study (26 formats sets)" \
  --note-file study/precision_findings.md --command "$commands"
