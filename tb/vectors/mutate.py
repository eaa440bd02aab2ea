#!/usr/bin/env python3
"""Makes a faulty copy of a vector directory for the negative tests (docs/chip-pins.md, "Vector files").

mutate.py SRC DST expect|input|truncate
  expect:   flips the expected value of one compared output (the middle compared word of vectors.hex,
            compared after its run's last cycle K); prints "cycle K pin P" of the flipped bit and updates
            manifest.json, so only the bench can catch it
  input:    flips spi_mosi_i in the SCK-high run whose rising edge samples the MSB of the first ReadOut
            command byte (0x04 becomes 0x84, an unknown command; in a set without samples the first
            ReadReg, 0x02 becomes 0x82); prints "cycle K pin spi_mosi_i" (K: the rising edge) and updates
            manifest.json
  truncate: drops the last line of vectors.hex without updating manifest.json (the hash check must refuse)
Both flips change one word in place, so the word count (and the Verilator build of that depth) stays."""
import hashlib
import json
import shutil
import sys
from pathlib import Path

OUT_PINS = ["spi_miso_o", "irq_o"]
SCK, CSN, MOSI = 1, 2, 3          # bits of the input field (host/vectors/pin_vectors.hpp InPin)
EXPECT_SHIFT, MASK_SHIFT, RUN_SHIFT = 4, 6, 8   # vectors.hex word fields (host/vectors/vector_files.hpp)
READ_OUT = 0x04                   # model/formats/chip_pins.def CmdReadOut
READ_REG = 0x02                   # model/formats/chip_pins.def CmdReadReg
HEX = "vectors.hex"


def rehash(d: Path, name: str) -> None:
    m = json.loads((d / "manifest.json").read_text())
    m["files"][name] = hashlib.sha256((d / name).read_bytes()).hexdigest()
    (d / "manifest.json").write_text(json.dumps(m, indent=2) + "\n")


def runs(words):
    """Yields (word index, first cycle, run length) of every vectors.hex word."""
    cycle = 0
    for j, w in enumerate(words):
        n = (w >> RUN_SHIFT) + 1
        yield j, cycle, n
        cycle += n


def rises_of_command_bytes(words):
    """Yields (word index, cycle of the MSB's rising SCK edge, command byte) per transaction."""
    in_cs, bits, first_rise = False, [], None
    prev_sck = 0
    for j, cycle, _ in runs(words):
        w = words[j]
        cs_low = not (w >> CSN) & 1
        sck = (w >> SCK) & 1
        if cs_low and not in_cs:
            in_cs, bits, first_rise = True, [], None
        if not cs_low:
            in_cs = False
        if in_cs and sck and not prev_sck and len(bits) < 8:
            if first_rise is None:
                first_rise = (j, cycle)
            bits.append((w >> MOSI) & 1)
            if len(bits) == 8:
                yield first_rise[0], first_rise[1], int("".join(map(str, bits)), 2)
        prev_sck = sck


def write_words(d: Path, words) -> None:
    (d / HEX).write_text("".join(format(w, "03x") + "\n" for w in words))
    rehash(d, HEX)


def main() -> int:
    src, dst, kind = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3]
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("obj_verilator"))
    if kind in ("expect", "input"):
        words = [int(x, 16) for x in (dst / HEX).read_text().split()]
    if kind == "expect":
        compared = [(j, c + n - 1, k) for j, c, n in runs(words)
                    for k in range(len(OUT_PINS)) if (words[j] >> (MASK_SHIFT + k)) & 1]
        j, cycle, k = compared[len(compared) // 2]
        words[j] ^= 1 << (EXPECT_SHIFT + k)
        write_words(dst, words)
        print(f"cycle {cycle} pin {OUT_PINS[k]}")
    elif kind == "input":
        cmds = list(rises_of_command_bytes(words))
        # A set without samples (--program-only) has no ReadOut: its first ReadReg then.
        hit = next(((j, c) for j, c, b in cmds if b == READ_OUT), None)
        if hit is None:
            hit = next((j, c) for j, c, b in cmds if b == READ_REG)
        words[hit[0]] ^= 1 << MOSI
        write_words(dst, words)
        print(f"cycle {hit[1]} pin spi_mosi_i")
    elif kind == "truncate":
        lines = (dst / HEX).read_text().splitlines()
        (dst / HEX).write_text("\n".join(lines[:-1]) + "\n")
    else:
        print(f"mutate.py: unknown kind {kind}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
