#!/usr/bin/env bash
# tb/vectors/test_vectors.sh WCEFUSE TRACE SAMPLES OUT SIM...: the vector flow end to end (ctest
# test_vectors_<sim>): generates vectors of the first SAMPLES records of TRACE (SAMPLES = program: the
# reset and register programming only, no sample), runs them on every SIM
# (0 mismatches), then the negative cases: one expected bit flipped and one input bit flipped must fail
# naming a cycle and a pin, and a truncated file must be refused by the manifest check; vectors.stil
# must pass tb/vectors/check_stil.py with the manifest's vector count. WF_VEC_NETLIST=DIR: every run is
# on the mapped wf_chip netlist in DIR (tb/vectors/run.sh NETLIST_DIR; test_gate_vectors).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
wcefuse=$1 trace=$2 samples=$3 out=$4
shift 4
rm -rf "$out"
mkdir -p "$out"
if [ "$samples" = program ]; then
  "$wcefuse" vectors "$trace" -o "$out/good" --program-only
else
  "$wcefuse" vectors "$trace" -o "$out/good" --samples "$samples"
fi
echo "== STIL: vectors.stil parses and holds every cycle of the manifest"
python3 "$here/check_stil.py" "$out/good/vectors.stil" "$(python3 "$here/check_manifest.py" "$out/good")"
export WF_VEC_BUILD="${WF_VEC_BUILD:-$out/vbuild}"
for sim in "$@"; do
  echo "== $sim: golden vectors"
  "$here/run.sh" "$out/good" "$sim" ${WF_VEC_NETLIST:-}
  for kind in expect input; do
    echo "== $sim: one $kind bit flipped"
    python3 "$here/mutate.py" "$out/good" "$out/$kind" "$kind"
    if "$here/run.sh" "$out/$kind" "$sim" ${WF_VEC_NETLIST:-} > "$out/$kind.log" 2>&1; then
      echo "FAIL: the bench accepted a flipped $kind bit"; exit 1
    fi
    grep -E "^mismatch at cycle [0-9]+ pin (spi_miso_o|irq_o)" "$out/$kind.log" | head -3
    grep -Eq "^mismatch at cycle [0-9]+ pin (spi_miso_o|irq_o)" "$out/$kind.log" \
      || { echo "FAIL: no cycle and pin named"; cat "$out/$kind.log"; exit 1; }
  done
  if [ "$(python3 "$here/mutate.py" "$out/good" "$out/expect" expect)" != \
       "$(grep -Eo "^mismatch at cycle [0-9]+ pin [a-z_]+" "$out/expect.log" | head -1 | sed 's/^mismatch at //')" ]; then
    echo "FAIL: the flipped expected bit was not the first mismatch named"; exit 1
  fi
done
echo "== manifest: a truncated file is refused"
python3 "$here/mutate.py" "$out/good" "$out/truncated" truncate
if python3 "$here/check_manifest.py" "$out/truncated" 2> "$out/truncated.log"; then
  echo "FAIL: truncated file accepted"; exit 1
fi
cat "$out/truncated.log"
echo "test_vectors: all cases passed"
