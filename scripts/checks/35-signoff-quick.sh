#!/usr/bin/env bash
# Quick gate-level sign-off check (docs/silicon.md): maps one small block (wf_heading) to the OSU 0.18 um
# cells and runs OpenSTA on it, so a break in the mapping or timing flow shows in CI. About 10 s of CPU
# (40 s wall on the loaded 2-core machine). The whole flow (wf_top, gate-level simulation, power) is
# `bash scripts/syn/signoff.sh OUT_DIR`, not run by CI (it takes longer than 5 minutes).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bash scripts/syn/signoff.sh "$out" wf_heading
python3 -c "
import json, sys
r = json.load(open('$out/signoff.json'))
ok = r['cells'] > 0 and r['flops'] > 0 and r['fmax_mhz'] > 0 and r['slack_ns_at_check_clock'] > 0
sys.exit(0 if ok else 'signoff quick check: empty netlist or negative slack: %s' % r)
"
echo "35-signoff-quick: wf_heading mapped and timed"
