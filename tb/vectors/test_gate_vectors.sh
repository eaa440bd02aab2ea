#!/usr/bin/env bash
# tb/vectors/test_gate_vectors.sh WCEFUSE TRACE SAMPLES OUT: the pin-level vector flow on the mapped
# gate-level netlist of wf_chip (ctest test_gate_vectors, label signoff): maps wf_chip to the OSU 0.18 um
# cells and makes its simulation netlist (scripts/syn/signoff.sh OUT/netlist wf_chip, reused when newer
# than the RTL), then tb/vectors/test_vectors.sh on that netlist with Verilator: the golden vectors with
# 0 mismatches, the flipped expected and input bits caught with cycle and pin, the truncated file refused.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
wcefuse=$1 trace=$2 samples=$3 out=$4
mkdir -p "$out/netlist"
start=$(date +%s)
bash "$here/../../scripts/syn/signoff.sh" "$out/netlist" wf_chip
echo "test_gate_vectors: netlist ready ($(( $(date +%s) - start )) s)"
WF_VEC_NETLIST="$out/netlist" WF_VEC_BUILD="$out/netlist/vec_obj" \
  bash "$here/test_vectors.sh" "$wcefuse" "$trace" "$samples" "$out/flow" verilator
echo "test_gate_vectors: done ($(( $(date +%s) - start )) s)"
