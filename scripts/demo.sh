#!/usr/bin/env bash
# The main job on a fresh machine: installs what is missing, builds, and demonstrates what exists.
# Each part of the project adds its step to scripts/demo.d/ (run in name order).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset default
cmake --build --preset default -j "${WF_JOBS:-$(nproc)}"
export WF_BIN="$PWD/build/bin"
export WF_DEMO_OUT="${WF_DEMO_OUT:-$PWD/out/demo}"
mkdir -p "$WF_DEMO_OUT"
for step in scripts/demo.d/*.sh; do
  [ -e "$step" ] || continue
  printf '\n=== demo: %s ===\n' "$(basename "$step" .sh)"
  bash "$step"
done
printf '\ndemo outputs in %s\n' "$WF_DEMO_OUT"
