#!/usr/bin/env bash
# Yosys 0.23 synthesis of one RTL top (default wf_top) from rtl/wf_rtl.f: fails on any latch, on
# `check` problems (multiple drivers, combinational loops), and prints the cell statistics.
#   scripts/syn/synth.sh [TOP] [OUT_DIR] [coarse|full]
# coarse (default, what scripts/checks/30-rtl.sh runs, about a minute): elaboration, processes, FSM and
# memory extraction, coarse word-level cells; latches appear at the process stage, so this proves the
# no-latch property. full: gate-level mapping and ABC as well (tens of minutes for wf_top: the 34x34
# multiplier and the wide casts), for area figures.
set -euo pipefail
cd "$(dirname "$0")/../.."
top=${1:-wf_top}
out=${2:-/tmp/wf-syn}
mode=${3:-coarse}
case "$mode" in
  coarse) run="-run begin:fine" ;;
  full) run="" ;;
  *) echo "synth: mode must be coarse or full, not $mode"; exit 2 ;;
esac
mkdir -p "$out"
mapfile -t files < <(grep -v '^#' rtl/wf_rtl.f | sed '/^\s*$/d')
yosys -q -l "$out/$top.log" -p "
  read_verilog -sv ${files[*]};
  hierarchy -check -top $top;
  synth -top $top -flatten $run;
  select -assert-none t:\$_DLATCH* t:\$dlatch* t:\$adlatch* t:\$_SR_* t:\$sr;
  check -assert;
  tee -o $out/$top.stat stat;
  write_json $out/$top.json"
if grep -q '^Latch inferred' "$out/$top.log"; then
  echo "synth: latch inferred in $top"; grep '^Latch inferred' "$out/$top.log"; exit 1
fi
grep -E 'Number of cells|\$_(DFF|MUL|AND|OR|XOR|MUX)|\$mul' "$out/$top.stat" | head -20 || true
echo "synth: $top synthesized ($mode) without latches ($out/$top.stat)"
