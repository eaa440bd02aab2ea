# shellcheck shell=bash
# Verilator options for simulating a mapped Yosys netlist with the OSU 0.18 um cell models
# (cells_fn.v), and when a kept build of a simulator may be reused, sourced by scripts/syn/signoff.sh
# (wf_top) and tb/vectors/run.sh (wf_chip): one list and one rule, so both benches simulate a netlist the
# same way (docs/silicon.md, docs/chip-pins.md).
# - Verilator, not Icarus: Icarus runs the 47k-cell netlist at a few cycles per second (zero-delay
#   event storms through the multiplier array).
# - C++ at -O0: at -O2 the build of 47k cells alone takes longer than the run.
# - -fno-dfg: with Verilator 5.006's data-flow-graph optimizer the netlist (split or not) disagreed with
#   the model on every record (an XNOR of two 0 inputs traced as 0 in the idle multiplier); Icarus with
#   the same cell models agreed, so the netlist was right and the simulator wrong.
# - -fno-const-bit-op-tree: the same kind of miscompile in the bit-operation tree rewrite (a known bug of
#   Verilator 5.0x on Yosys netlists, fixed upstream after 5.006): the chip's netlist ran right without
#   it, but the netlists of narrower formats sets (study/precision.toml's leanest, lean_newton2) ran 125
#   cycles a sample instead of 107 and disagreed on every field from the first record, while the RTL and
#   Yosys's unmapped netlist of the same set, and Icarus on the mapped one, agreed with the model.
netlist_verilator_opts=(-O1 -fno-dfg -fno-const-bit-op-tree -Wno-UNOPTFLAT -Wno-TIMESCALEMOD
  -MAKEFLAGS "OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0")

# The freshness rule of a kept simulator build, one for both benches: a build is reused only when it is
# newer than its inputs and than the file that records the options it was built with.
# keep_build_flags FILE WORD...: writes the words to FILE, one per line (a word may hold spaces, as the
# -MAKEFLAGS value does), unless FILE holds them already: FILE's time is when the options last changed.
keep_build_flags() {
  local file=$1
  shift
  if [ -f "$file" ] && [ "$(cat "$file")" == "$(printf '%s\n' "$@")" ]; then return 0; fi
  printf '%s\n' "$@" > "$file"
}
# build_is_current BIN INPUT...: true when BIN exists and is newer than every INPUT (list the options file
# of keep_build_flags among them).
build_is_current() {
  [ -e "$1" ] || return 1
  local bin=$1
  shift
  local f
  for f in "$@"; do [ "$f" -nt "$bin" ] && return 1; done
  return 0
}
