#!/usr/bin/env bash
# Demo step 4: evaluate every track against the run's truth (docs/evaluation.md), write report.json,
# then print one summary table and write the plots (scripts/plot/demo_summary.py).
set -euo pipefail
: "${WF_BIN:?set by scripts/demo.sh}" "${WF_DEMO_OUT:?set by scripts/demo.sh}"
for run in line_600mm l_shape; do "$WF_BIN/wcefuse" evaluate "$WF_DEMO_OUT/$run" > /dev/null; done
/usr/bin/python3 scripts/plot/demo_summary.py "$WF_DEMO_OUT" line_600mm l_shape
