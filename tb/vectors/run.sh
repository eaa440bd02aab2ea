#!/usr/bin/env bash
# tb/vectors/run.sh DIR icarus|verilator: checks DIR's files against manifest.json, then runs the
# self-checking bench wf_chip_vectors_tb on them (docs/chip-pins.md, "Vector files"). Exit 0 only on
# "N vectors, 0 mismatches". WF_VEC_BUILD (optional): directory where Verilator builds are kept and
# reused (one per vector count), so repeated runs of the same length compile once.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(cd "$1" && pwd)
sim=$2
n=$(python3 "$root/tb/vectors/check_manifest.py" "$dir")
mapfile -t rtl < <(grep -v '^#' "$root/rtl/wf_rtl.f" | sed '/^\s*$/d' | sed "s|^|$root/|")
tb="$root/tb/vectors/wf_chip_vectors_tb.sv"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
case "$sim" in
  icarus)
    vvp_dir=$(mktemp -d)
    iverilog -g2012 -o "$vvp_dir/tb.vvp" -s wf_chip_vectors_tb -Pwf_chip_vectors_tb.Depth="$n" "${rtl[@]}" "$tb" \
      2> >(grep -v 'sorry: constant selects' >&2)
    vvp -n "$vvp_dir/tb.vvp" +dir="$dir" +n="$n" | tee "$log" || true
    rm -rf "$vvp_dir"
    ;;
  verilator)
    build=${WF_VEC_BUILD:-$dir/obj_verilator}/depth_$n
    if [ ! -x "$build/Vwf_chip_vectors_tb" ]; then
      mkdir -p "$build"
      verilator --binary --timing -Wno-fatal -Wno-lint -Wno-style -O2 --Mdir "$build" -j 2 \
        --top-module wf_chip_vectors_tb -GDepth="$n" "${rtl[@]}" "$tb" > "$build/build.log" 2>&1 \
        || { cat "$build/build.log"; exit 1; }
    fi
    "$build/Vwf_chip_vectors_tb" +dir="$dir" +n="$n" | tee "$log" || true
    ;;
  *)
    echo "run.sh: simulator must be icarus or verilator, not $sim" >&2
    exit 2
    ;;
esac
if grep -q "^mismatch at" "$log"; then exit 1; fi
grep -Eq "^$n vectors, 0 mismatches$" "$log"
