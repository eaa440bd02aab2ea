#!/usr/bin/env bash
# RTL check (docs/rtl.md, "Conventions"): the three tools agree on the RTL subset.
#   1. Verilator 5.006 --lint-only -Wall: zero warnings (waivers only in rtl/lint.vlt), for wf_top, for
#      the pin-level chip wf_chip and for every unit wrapper in tb/units/
#   2. Yosys 0.23 synthesizes wf_chip (the pin-level top, wf_top inside) with no latches (scripts/syn/synth.sh)
#   3. Icarus Verilog 11 compiles everything with -g2012 (RTL, unit wrappers, vector benches)
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t rtl < <(grep -v '^#' rtl/wf_rtl.f | sed '/^\s*$/d')

echo "30-rtl: verilator --lint-only -Wall"
for top in wf_top wf_chip; do
  verilator --lint-only -Wall rtl/lint.vlt "${rtl[@]}" --top-module "$top"
done
for unit in tb/units/*.sv; do
  verilator --lint-only -Wall rtl/lint.vlt "${rtl[@]}" "$unit" --top-module "$(basename "$unit" .sv)"
done
echo "30-rtl: lint clean (${#rtl[@]} RTL files)"

echo "30-rtl: yosys synthesis of wf_chip (wf_top inside)"
bash scripts/syn/synth.sh wf_chip "${WF_SYN_OUT:-/tmp/wf-syn-check}"

echo "30-rtl: iverilog -g2012"
ivl_out=$(mktemp -d)
trap 'rm -rf "$ivl_out"' EXIT
iverilog -g2012 -Wall -o "$ivl_out/rtl.vvp" -s wf_top "${rtl[@]}" > "$ivl_out/log" 2>&1 || { cat "$ivl_out/log"; exit 1; }
iverilog -g2012 -Wall -o "$ivl_out/chip.vvp" -s wf_chip "${rtl[@]}" >> "$ivl_out/log" 2>&1 || { cat "$ivl_out/log"; exit 1; }
for unit in tb/units/*.sv tb/vectors/*.sv; do
  [ -e "$unit" ] || continue
  iverilog -g2012 -Wall -o "$ivl_out/unit.vvp" -s "$(basename "$unit" .sv)" "${rtl[@]}" "$unit" >> "$ivl_out/log" 2>&1 \
    || { cat "$ivl_out/log"; exit 1; }
done
# Icarus 11 says "sorry: constant selects in always_* processes ..." for a constant part-select inside
# always_comb: it then makes the process sensitive to the whole vector, which changes nothing for
# synthesizable code. Every other message fails the check.
if grep -v 'sorry: constant selects in always_\* processes are not currently supported' "$ivl_out/log" | grep -q .; then
  echo "30-rtl: iverilog printed warnings"; exit 1
fi
echo "30-rtl: all three tools agree"
