#!/usr/bin/env bash
# tb/vectors/run.sh DIR icarus|verilator [NETLIST_DIR]: checks DIR's files against manifest.json, then runs
# the self-checking bench wf_chip_vectors_tb on them (docs/chip-pins.md, "Vector files"). Exit 0 only on
# "N vectors, 0 mismatches". WF_VEC_BUILD (optional): directory where Verilator builds are kept and
# reused (one per vectors.hex word count), so repeated runs of the same length compile once; a kept build
# older than the RTL (or netlist) it was built from, or built with other options, is rebuilt.
# NETLIST_DIR: run the mapped gate-level netlist of wf_chip instead of the RTL: the directory of
# `scripts/syn/signoff.sh OUT wf_chip` after `scripts/syn/chip_netlist.sh OUT` (wf_chip_sim.v and the
# cell models cells_fn.v). Verilator builds it with the options signoff.sh gives the wf_top netlist
# (scripts/syn/netlist_sim_flags.sh); the build takes minutes.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(cd "$1" && pwd)
sim=$2
netlist=${3:-}
read -r n words < <(python3 "$root/tb/vectors/check_manifest.py" "$dir" vectors hex_words)
tb="$root/tb/vectors/wf_chip_vectors_tb.sv"
if [ -n "$netlist" ]; then
  netlist=$(cd "$netlist" && pwd)
  for f in wf_chip_sim.v cells_fn.v; do
    [ -e "$netlist/$f" ] || { echo "run.sh: $netlist/$f missing (scripts/syn/chip_netlist.sh makes it)" >&2; exit 2; }
  done
  dut=("$root/rtl/wf_formats_pkg.sv" "$netlist/cells_fn.v" "$netlist/wf_chip_sim.v")
  defs=(-DWF_NETLIST)
  tag=netlist_
else
  mapfile -t dut < <(grep -v '^#' "$root/rtl/wf_rtl.f" | sed '/^\s*$/d' | sed "s|^|$root/|")
  defs=()
  tag=
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
case "$sim" in
  icarus)
    vvp_dir=$(mktemp -d)
    # Icarus 11 makes every always_comb wait on its own inputs or a shared event, and vvp threads all
    # those waits through one list: a wake-up of one always_comb block re-runs every always_comb block
    # compiled before it (docs/chip-pins.md, "Icarus"). The RTL is compiled with always_comb read as
    # always @*, which runs each block only when its own inputs change (it differs from always_comb only
    # in not running at time 0 and not seeing signals a called function reads besides its arguments, and
    # the RTL's functions read only their arguments). WF_VEC_ICARUS_COMB=1 compiles the RTL as written.
    if [ -z "$netlist" ] && [ "${WF_VEC_ICARUS_COMB:-0}" != 1 ]; then
      mkdir -p "$vvp_dir/rtl"
      for k in "${!dut[@]}"; do
        sed 's/\<always_comb\>/always @*/' "${dut[$k]}" > "$vvp_dir/rtl/$k.sv"
        dut[$k]="$vvp_dir/rtl/$k.sv"
      done
    fi
    iverilog -g2012 "${defs[@]}" -o "$vvp_dir/tb.vvp" -s wf_chip_vectors_tb \
      -Pwf_chip_vectors_tb.Depth="$words" "${dut[@]}" "$tb" 2> >(grep -v 'sorry: constant selects' >&2)
    vvp -n "$vvp_dir/tb.vvp" +dir="$dir" +words="$words" | tee "$log" || true
    rm -rf "$vvp_dir"
    ;;
  verilator)
    build=${WF_VEC_BUILD:-$dir/obj_verilator}/${tag}depth_$words
    source "$root/scripts/syn/netlist_sim_flags.sh"
    if [ -n "$netlist" ]; then
      opts=("${netlist_verilator_opts[@]}")
    else
      opts=(-O2)
    fi
    vopts=(--binary --timing -Wno-fatal -Wno-lint -Wno-style "${opts[@]}" "${defs[@]}" -j 2
      --top-module wf_chip_vectors_tb -GDepth="$words")
    mkdir -p "$build"
    # A kept build is reused only if it is newer than its sources and than its options (build.flags):
    # the rule of scripts/syn/netlist_sim_flags.sh, which signoff.sh applies to its netlist simulator.
    keep_build_flags "$build/build.flags" "${vopts[@]}"
    if ! build_is_current "$build/Vwf_chip_vectors_tb" "$build/build.flags" "${dut[@]}" "$tb"; then
      nice verilator "${vopts[@]}" --Mdir "$build" "${dut[@]}" "$tb" \
        > "$build/build.log" 2>&1 || { cat "$build/build.log"; exit 1; }
    fi
    "$build/Vwf_chip_vectors_tb" +dir="$dir" +words="$words" | tee "$log" || true
    ;;
  *)
    echo "run.sh: simulator must be icarus or verilator, not $sim" >&2
    exit 2
    ;;
esac
if grep -q "^mismatch at" "$log"; then exit 1; fi
grep -Eq "^$n vectors, 0 mismatches$" "$log"
