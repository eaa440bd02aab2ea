#!/usr/bin/env bash
# Firmware checks (docs/firmware.md):
#   1. ATmega32U4 cross build (firmware/avr, preset avr -> build-avr/) and avr-size budget:
#      flash (text+data) <= 32768 B, static RAM (data+bss) + stack reserve <= 2560 B, figures printed;
#   2. the belt image in simavr: UART capture decoded to belt.csv, compared with the replayed table;
#   3. a libFuzzer run (clang, ASan+UBSan) of every protocol decoder, WF_FUZZ_SECONDS (default 30).
# Environment: WF_BIN (host binaries, default build/bin), WF_FUZZ_SECONDS, WF_FUZZ_DIR (default build-fuzz).
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD
bin=${WF_BIN:-$root/build/bin}
fuzz_dir=${WF_FUZZ_DIR:-$root/build-fuzz}
fuzz_seconds=${WF_FUZZ_SECONDS:-30}
flash_max=32768
ram_max=2560
stack_reserve=512   # bytes kept free for the stack (deepest call chain measured by -fstack-usage)

echo "--- avr cross build (preset avr)"
cmake --preset avr >/dev/null && cmake --build --preset avr

echo "--- avr-size (flash <= $flash_max B; data+bss+$stack_reserve B stack <= $ram_max B)"
fail=0
for img in wf_capsule wf_belt wf_belt_sim; do
  elf=build-avr/bin/$img.elf
  read -r text data bss _ < <(avr-size "$elf" | awk 'NR==2 {print $1, $2, $3}')
  flash=$((text + data))
  ram=$((data + bss))
  awk -v n="$img" -v f="$flash" -v fm="$flash_max" -v r="$ram" -v rm="$ram_max" -v s="$stack_reserve" \
    'BEGIN { printf "%-12s flash %6d B (%4.1f %%)  RAM %5d B static (%4.1f %%), %d B with stack reserve\n",
             n, f, 100 * f / fm, r, 100 * r / rm, r + s }' 
  if [ "$img" != wf_belt_sim ]; then
    if [ "$flash" -gt "$flash_max" ] || [ $((ram + stack_reserve)) -gt "$ram_max" ]; then
      echo "FAIL: $img does not fit the ATmega32U4"; fail=1
    fi
  fi
done
for img in wf_capsule wf_belt; do
  echo "$img largest stack frames (-fstack-usage, bytes):"
  find build-avr -path "*/CMakeFiles/$img.dir/*" -name '*.su' -exec cat {} + | sort -t$'\t' -k2 -n | tail -3 | sed 's/^/  /'
done
[ "$fail" = 0 ]

echo "--- simavr: belt image -> UART capture -> belt.csv"
if [ -x "$bin/wf_simavr_belt" ]; then
  "$bin/wf_simavr_belt" build-avr/bin/wf_belt_sim.elf build-avr/simavr-run
else
  echo "FAIL: $bin/wf_simavr_belt missing (host build with libsimavr-dev)"; exit 1
fi

echo "--- libFuzzer: protocol decoders for ${fuzz_seconds} s"
mkdir -p "$fuzz_dir/obj" "$fuzz_dir/corpus"
san="-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1"
for c in firmware/protocol/*.c; do
  clang -std=c11 $san -fsanitize=fuzzer-no-link -I. -c "$c" -o "$fuzz_dir/obj/$(basename "$c").o"
done
clang++ -std=c++20 $san -I. -isystem /usr/include/eigen3 -DWF_FUZZ \
  tests/firmware/fuzz_fw_decoder.cpp host/link/stream_codec.cpp "$fuzz_dir"/obj/*.o \
  -o "$fuzz_dir/fuzz_fw_decoder"
# Seed with real traffic: slices of the simavr capture (a few belt packets each; short inputs keep
# the execution rate high).
for k in 0 1 2 3; do
  dd if=build-avr/simavr-run/uart.bin of="$fuzz_dir/corpus/simavr_$k.bin" bs=300 skip=$((k * 7)) count=1 2>/dev/null
done
"$fuzz_dir/fuzz_fw_decoder" -max_total_time="$fuzz_seconds" -print_final_stats=1 -max_len=512 \
  "$fuzz_dir/corpus" 2>"$fuzz_dir/fuzz.log" || { tail -40 "$fuzz_dir/fuzz.log"; echo "FAIL: fuzzer finding"; exit 1; }
grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$fuzz_dir/fuzz.log"
echo "firmware checks passed"
