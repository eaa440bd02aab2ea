#!/usr/bin/env bash
# Gate-level sign-off of the chip on the OSU 0.18 um standard cells (docs/silicon.md; settings in
# scripts/syn/signoff.toml):
#   scripts/syn/signoff.sh [OUT_DIR] [TOP]
# TOP = wf_top (default), the whole flow:
#   1. Yosys mapping (scripts/syn/signoff.ys.in) -> OUT_DIR/wf_top.v, area per block (netlist_area.py)
#   2. OpenSTA timing (sta_timing.tcl): critical path, fmax, slack at the needed clock (cycles per
#      sample x sample rate) and at the check clock
#   3. golden traces of the activity scenarios (`wcefuse simulate` + `wcefuse trace`; WCEFUSE names the
#      binary, default build/bin/wcefuse), one gate-level simulator of the netlist (Verilator, zero-delay
#      cell models generated from the liberty, the vector bench tb/gate/wf_top_vectors_tb.sv, the trace
#      a run-time argument)
#   4. at the same time on the machine's cores: the equivalence run (every record of the equivalence
#      trace compared with the model, then OpenSTA per-instance power at the needed clock at 0 and 1
#      toggle per cycle, sta_power.tcl) and per activity scenario a run that dumps a window of its trace
#      and counts the switching activity per net (vcd_activity.py); then power from both
#      (power_from_activity.py)
#   5. OUT_DIR/signoff.json and OUT_DIR/silicon.md (signoff_report.py); with WF_SIGNOFF_DOCS=1 also
#      docs/silicon.md
# TOP = one block (e.g. wf_heading, what scripts/checks/30-rtl.sh runs): steps 1 and 2 at the check
# clock only.
# TOP = wf_chip (the pin-level chip, docs/chip-pins.md): steps 1 and 2, then the simulation netlist
# OUT_DIR/wf_chip_sim.v and the cell models OUT_DIR/cells_fn.v; with WF_SIGNOFF_VECTORS=VEC_DIR (a
# directory of `wcefuse vectors`) also the pin-level vector bench on the netlist (tb/vectors/run.sh
# VEC_DIR verilator OUT_DIR; its Verilator build is kept in OUT_DIR/vec_obj).
# WF_FORMATS_PKG=FILE: the formats package of another formats set (a build with -DWF_FORMATS_DEF or
# -DWF_FORMATS_OVERRIDES writes it to BUILD/generated/rtl/wf_formats_pkg.sv; docs/sweep.md) in place of
# rtl/wf_formats_pkg.sv, for the mapping and the netlist simulation; with WCEFUSE=BUILD/bin/wcefuse the
# traces follow the same set (a binary of another set makes the equivalence check fail, not pass).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-/tmp/wf-signoff}
top=${2:-wf_top}
settings=scripts/syn/signoff.toml
mkdir -p "$out"
out=$(cd "$out" && pwd)
setting() { python3 -c "import tomllib,sys; d=tomllib.load(open('$settings','rb')); v=d['$1']['$2']; print(' '.join(map(str,v)) if isinstance(v,list) else v)"; }
lib=$(setting library liberty)
ge_cell=$(setting library ge_cell)
check_mhz=$(setting clock check_mhz)
sample_hz=$(setting clock sample_hz)
start=$(date +%s)
stamp() { echo "signoff: $* ($(( $(date +%s) - start )) s, load $(cut -d' ' -f1-3 /proc/loadavg))"; }

# ---- 1. mapping -----------------------------------------------------------------------------------
pkg=${WF_FORMATS_PKG:-rtl/wf_formats_pkg.sv}
[ -f "$pkg" ] || { echo "signoff: WF_FORMATS_PKG=$pkg: no such file"; exit 2; }
pkg=$(realpath "$pkg")
mapfile -t files < <(grep -v '^#' rtl/wf_rtl.f | sed '/^\s*$/d' | sed "s|^rtl/wf_formats_pkg.sv\$|$pkg|")
grep -qx "$pkg" <(printf '%s\n' "${files[@]}") || { echo "signoff: rtl/wf_rtl.f does not list rtl/wf_formats_pkg.sv"; exit 2; }
# A step whose outputs are newer than its inputs is not re-run (WF_SIGNOFF_FRESH=1 re-runs every step):
# mapping and the gate-level simulator build are deterministic and take most of the flow's time.
reused=()   # steps not re-run (their outputs were newer than their inputs), named in the report
# The netlist simulator's options and the freshness rule of a kept build (build_is_current, shared with
# tb/vectors/run.sh).
source scripts/syn/netlist_sim_flags.sh
fresh() {  # output input...: true when output exists and is newer than every input, unless WF_SIGNOFF_FRESH=1
  [ "${WF_SIGNOFF_FRESH:-0}" != 1 ] || return 1
  build_is_current "$@"
}
if fresh "$out/$top.v" "${files[@]}" scripts/syn/signoff.ys.in; then
  stamp "netlist $out/$top.v is newer than the RTL: mapping not re-run"
  reused+=(mapping)
else
  sed "s|@FILES@|${files[*]}|; s|@TOP@|$top|g; s|@LIB@|$lib|g; s|@OUT@|$out|g" scripts/syn/signoff.ys.in > "$out/map.ys"
  nice yosys -q -l "$out/yosys.log" -s "$out/map.ys"
fi
# Blocks: name = instance prefix in wf_top (everything else, the sequencer, operand mux and the latched
# input record, is "glue").
blocks=(calib=u_calib ahrs=u_ahrs heading=u_heading flow_accum=u_flow fusion=u_fusion mul=u_mul
        registers=u_regs)
area_args=()
sta_blocks=""
if [ "$top" = wf_top ]; then
  for b in "${blocks[@]}"; do
    area_args+=(--block "${b#*=}*=${b%%=*}")
    sta_blocks+="${b%%=*} ${b#*=} "
  done
fi
python3 scripts/syn/netlist_area.py "$out/$top.v" "$lib" "$out/area.json" --ge-cell "$ge_cell" "${area_args[@]}"
stamp "mapped $top"

# ---- 2. timing ------------------------------------------------------------------------------------
sta_run() {  # period_ns tag
  cat > "$out/sta_$2.tcl" <<TCL
set lib $lib
set netlist $out/$top.v
set top $top
set period_ns $1
set blocks {$sta_blocks}
source $PWD/scripts/syn/sta_timing.tcl
TCL
  nice sta -no_splash -exit "$out/sta_$2.tcl" > "$out/sta_$2.log" 2>&1
  if grep -q '^Error' "$out/sta_$2.log"; then grep '^Error' "$out/sta_$2.log" | head; exit 1; fi
}
check_ns=$(python3 -c "print(1e3 / $check_mhz)")
sta_run "$check_ns" check
stamp "timing at $check_mhz MHz: $(grep 'wf_slack total' "$out/sta_check.log")"
# Cell models and the simulation netlist OUT_DIR/TOP_sim.v: every internal vector split into single-bit
# nets (Yosys splitnets), so that Verilator sees no apparent combinational cycle through a bus (a carry
# chain named as one bus; Verilator 5 evaluates such a cycle once, without iterating). Splitting alone
# did not make the run match the model: -fno-dfg below did (whether the split is still needed with it
# was not tested). Net names stay those of the timing netlist (`u_mul.a_i[3]`), so the activity of a net
# applies to the same net there.
sim_netlist() {
  fresh "$out/cells_fn.v" "$lib" scripts/syn/liberty_models.py || python3 scripts/syn/liberty_models.py "$lib" "$out/cells_fn.v"
  if fresh "$out/${top}_sim.v" "$out/$top.v"; then
    reused+=(simulation-netlist)
  else
    sed "s|@LIB@|$lib|g; s|@IN@|$out/$top.v|g; s|@OUT@|$out/${top}_sim.v|g; s|@TOP@|$top|g" \
      scripts/syn/simnet.ys.in > "$out/simnet.ys"
    nice yosys -q -l "$out/simnet.log" -s "$out/simnet.ys"
  fi
}
if [ "$top" = wf_chip ]; then
  sim_netlist
  stamp "simulation netlist $out/${top}_sim.v"
  if [ -n "${WF_SIGNOFF_VECTORS:-}" ]; then
    WF_VEC_BUILD="$out/vec_obj" bash tb/vectors/run.sh "$WF_SIGNOFF_VECTORS" verilator "$out"
    stamp "pin-level vectors of $WF_SIGNOFF_VECTORS on the netlist"
  fi
fi
if [ "$top" != wf_top ]; then
  python3 scripts/syn/signoff_report.py --out "$out" --settings "$settings" --top "$top" --quick --formats-pkg "$pkg"
  exit 0
fi

# ---- 3. traces and gate-level simulation ----------------------------------------------------------
wcefuse=${WCEFUSE:-build/bin/wcefuse}
method=$(setting activity method)
# WF_SIGNOFF_SCENARIOS="A B": the activity scenarios instead of signoff.toml's (the sweep's
# signoff_activity, docs/sweep.md); energy per sample is reported on the first.
read -r -a scenarios <<< "${WF_SIGNOFF_SCENARIOS:-$(setting activity scenarios)}"
equiv=$(setting activity equivalence_scenario)
win_from=$(setting activity window_from)
win_n=$(setting activity window_records)
# WF_SIGNOFF_EQUIV_TRACE=FILE: compare the netlist on this trace CSV (e.g. golden/traces/line_150mm.csv)
# instead of simulating the equivalence scenario; WF_SIGNOFF_UNTIL=equivalence: stop after the
# comparison (the gate-level ctest, tb/gate/CMakeLists.txt, runs the flow so).
until_step=${WF_SIGNOFF_UNTIL:-power}
mkdir -p "$out/runs"
if [ -n "${WF_SIGNOFF_EQUIV_TRACE:-}" ]; then
  equiv=$(basename "$WF_SIGNOFF_EQUIV_TRACE" .csv)
  python3 scripts/syn/trace_vectors.py "$WF_SIGNOFF_EQUIV_TRACE" "$out/runs/$equiv.vec"
fi
needed=("$equiv")
[ "$until_step" = equivalence ] || needed+=("${scenarios[@]}")
for s in "${needed[@]}"; do
  # A trace is made again when the tool or the scenario changed since (or with WF_SIGNOFF_FRESH=1): an
  # old trace carries the register map of the tool that wrote it.
  if fresh "$out/runs/$s.vec" "$wcefuse" "golden/scenarios/$s.toml"; then
    reused+=("trace-$s")
    continue
  fi
  nice "$wcefuse" simulate "golden/scenarios/$s.toml" -o "$out/runs/$s" -q --force
  nice "$wcefuse" trace "$out/runs/$s" -o "$out/runs/$s/trace.csv" --method "$method" > /dev/null
  python3 scripts/syn/trace_vectors.py "$out/runs/$s/trace.csv" "$out/runs/$s.vec"
done
sim_netlist
# The netlist's options are scripts/syn/netlist_sim_flags.sh's (why each: there); only the netlist's nets
# are traced (depth 2: bench, DUT), not the pins inside each cell model. The options are inputs of the
# build: they are kept in gl_flags.txt (keep_build_flags: rewritten only when they change), and the
# simulator must be newer than that file (a simulator built with other options is not reused; an edit of
# a comment is no change).
gl_flags=(--binary --timing --trace --trace-depth 2 -Wno-fatal -Wno-lint -Wno-style "${netlist_verilator_opts[@]}" -j 2
  --top-module wf_top_vectors_tb -o gl_tb)
keep_build_flags "$out/gl_flags.txt" "${gl_flags[@]}"
if fresh "$out/gl_obj/gl_tb" "$out/${top}_sim.v" "$out/cells_fn.v" tb/gate/wf_top_vectors_tb.sv "$pkg" "$out/gl_flags.txt"; then
  stamp "gate-level simulator is newer than the netlist: not rebuilt"
  reused+=(simulator-build)
else
  nice verilator "${gl_flags[@]}" -Mdir "$out/gl_obj" \
    "$pkg" "$out/cells_fn.v" "$out/${top}_sim.v" tb/gate/wf_top_vectors_tb.sv \
    > "$out/verilator.log" 2>&1 || { tail -30 "$out/verilator.log"; exit 1; }
  stamp "gate-level simulator built"
fi
# ---- 4. equivalence, activity and power -------------------------------------------------------------
# Three independent runs of the one simulator binary share the machine's cores: the equivalence run
# (every record of the equivalence trace, then OpenSTA at the clock it gives), and per activity scenario
# a run that dumps a window of its trace and counts the toggles per net. Every run compares its records
# with the model; the power step reads them only when all agree.
activity_run() {  # scenario: window of the trace dumped, toggles per net counted, the VCD removed
  local s=$1
  nice "$out/gl_obj/gl_tb" +vectors="$out/runs/$s.vec" +vcd="$out/runs/$s.vcd" +vcd_from="$win_from" \
    +max=$(( win_from + win_n )) > "$out/runs/$s.sim.log" || return 1
  grep -q '^mismatches 0$' "$out/runs/$s.sim.log" || return 1
  nice python3 scripts/syn/vcd_activity.py "$out/runs/$s.vcd" "$out/runs/$s.activity" --period-ns 1000 \
    --scope dut > "$out/runs/$s.activity.log" || return 1
  rm -f "$out/runs/$s.vcd"
}
declare -A activity_pid=()
if [ "$until_step" != equivalence ]; then
  for s in "${scenarios[@]}"; do
    activity_run "$s" &
    activity_pid[$s]=$!
  done
fi
nice "$out/gl_obj/gl_tb" +vectors="$out/runs/$equiv.vec" > "$out/equivalence.log"
cat "$out/equivalence.log"
stamp "gate-level equivalence on $equiv"
# Power from a simulation that disagrees with the model would be power of something else: stop.
if ! grep -q '^mismatches 0$' "$out/equivalence.log"; then
  echo "signoff: gate-level simulation disagrees with the model on $equiv"
  [ ${#activity_pid[@]} -eq 0 ] || kill "${activity_pid[@]}" 2>/dev/null || true
  exit 1
fi
[ "$until_step" = equivalence ] && { stamp "stopped after the equivalence check"; exit 0; }
cps=$(awk '/^cycles_per_sample/ {print $2}' "$out/equivalence.log")
clock_mhz=$(python3 -c "print($cps * $sample_hz / 1e6)")
need_ns=$(python3 -c "print(1e3 / $clock_mhz)")
sta_run "$need_ns" needed

# OpenSTA once at the needed clock (per-instance power at 0 and at 1 toggle per cycle), then per
# scenario: power = idle + toggles x (unit - idle).
cat > "$out/power.tcl" <<TCL
set lib $lib
set netlist $out/$top.v
set period_ns $need_ns
source $PWD/scripts/syn/sta_power.tcl
TCL
nice sta -no_splash -exit "$out/power.tcl" > "$out/power.log" 2>&1
if grep -q '^Error' "$out/power.log"; then grep '^Error' "$out/power.log" | head; exit 1; fi
stamp "timing and per-instance power at the needed clock ($clock_mhz MHz)"
for s in "${scenarios[@]}"; do
  if ! wait "${activity_pid[$s]}"; then
    echo "signoff: the activity run of $s failed or disagrees with the model"
    cat "$out/runs/$s.sim.log" "$out/runs/$s.activity.log" 2>/dev/null || true
    exit 1
  fi
  cat "$out/runs/$s.activity.log"
  python3 scripts/syn/power_from_activity.py "$out/power.log" "$out/$top.v" "$out/runs/$s.activity" \
    "$out/area.json" "$out/power_$s.json"
  stamp "power on $s"
done

# ---- 5. report ------------------------------------------------------------------------------------
python3 scripts/syn/signoff_report.py --out "$out" --settings "$settings" --top "$top" --formats-pkg "$pkg" --clock-mhz "$clock_mhz" \
  --cycles-per-sample "$cps" --scenarios "${scenarios[@]}" --equivalence "$equiv" \
  --elapsed "$(( $(date +%s) - start ))" --reused "${reused[@]}" ${WF_SIGNOFF_DOCS:+--docs docs/silicon.md}
stamp "done: $out/signoff.json"
