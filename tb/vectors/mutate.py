#!/usr/bin/env python3
"""Makes a faulty copy of a vector directory for the negative tests (docs/chip-pins.md, "Vector files").

mutate.py SRC DST expect|input|truncate
  expect:   flips the expected value of one compared output (the middle compared cycle); prints
            "cycle K pin P" of the flipped bit and updates manifest.json, so only the bench can catch it
  input:    flips spi_mosi_i in the cycle SCK rises for the MSB of the first ReadOut command byte (0x04
            becomes 0x84, an unknown command; in a set without samples the first ReadReg, 0x02 becomes
            0x82); updates manifest.json
  truncate: drops the last line of expect.hex without updating manifest.json (the hash check must refuse)"""
import hashlib
import json
import shutil
import sys
from pathlib import Path

OUT_PINS = ["spi_miso_o", "irq_o"]
SCK, CSN, MOSI = 1, 2, 3          # bits of the input word (host/vectors/pin_vectors.hpp InPin)
READ_OUT = 0x04                   # model/formats/chip_pins.def CmdReadOut
READ_REG = 0x02                   # model/formats/chip_pins.def CmdReadReg


def rehash(d: Path, name: str) -> None:
    m = json.loads((d / "manifest.json").read_text())
    m["files"][name] = hashlib.sha256((d / name).read_bytes()).hexdigest()
    (d / "manifest.json").write_text(json.dumps(m, indent=2) + "\n")


def rises_of_command_bytes(words):
    """Yields (cycle of the MSB's rising SCK edge, command byte) per transaction."""
    in_cs, bits, first_rise = False, [], None
    prev_sck = 0
    for i, w in enumerate(words):
        cs_low = not (w >> CSN) & 1
        sck = (w >> SCK) & 1
        if cs_low and not in_cs:
            in_cs, bits, first_rise = True, [], None
        if not cs_low:
            in_cs = False
        if in_cs and sck and not prev_sck and len(bits) < 8:
            if first_rise is None:
                first_rise = i
            bits.append((w >> MOSI) & 1)
            if len(bits) == 8:
                yield first_rise, int("".join(map(str, bits)), 2)
        prev_sck = sck


def main() -> int:
    src, dst, kind = Path(sys.argv[1]), Path(sys.argv[2]), sys.argv[3]
    if dst.exists():
        shutil.rmtree(dst)
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("obj_verilator"))
    if kind == "expect":
        exp = (dst / "expect.hex").read_text().split()
        mask = (dst / "mask.hex").read_text().split()
        compared = [(i, k) for i, m in enumerate(mask) for k in range(len(OUT_PINS)) if (int(m, 16) >> k) & 1]
        i, k = compared[len(compared) // 2]
        exp[i] = format(int(exp[i], 16) ^ (1 << k), "x")
        (dst / "expect.hex").write_text("\n".join(exp) + "\n")
        rehash(dst, "expect.hex")
        print(f"cycle {i} pin {OUT_PINS[k]}")
    elif kind == "input":
        words = [int(x, 16) for x in (dst / "inputs.hex").read_text().split()]
        cmds = list(rises_of_command_bytes(words))
        # A set without samples (--program-only) has no ReadOut: its first ReadReg then.
        cycle = next((c for c, b in cmds if b == READ_OUT), None)
        if cycle is None:
            cycle = next(c for c, b in cmds if b == READ_REG)
        words[cycle] ^= 1 << MOSI
        (dst / "inputs.hex").write_text("".join(format(w, "x") + "\n" for w in words))
        rehash(dst, "inputs.hex")
        print(f"cycle {cycle} pin spi_mosi_i")
    elif kind == "truncate":
        lines = (dst / "expect.hex").read_text().splitlines()
        (dst / "expect.hex").write_text("\n".join(lines[:-1]) + "\n")
    else:
        print(f"mutate.py: unknown kind {kind}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
