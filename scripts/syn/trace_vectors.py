#!/usr/bin/env python3
"""Converts a chip trace (`wcefuse trace`, CSV with `# reg NAME = RAW` header lines) into the vector file
read by tb/gate/wf_top_vectors_tb.sv: the register writes the lock-step harness makes for a trace
(every register in map order, then the control reset and the status clear: tb/cosim/stimulus.cpp,
trace_writes), then one line per record with the inputs and the expected outputs in
model/formats/fields.def order."""
import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def fields():
    """(name, direction) of every chip I/O record field, in fields.def order."""
    text = (ROOT / "model/formats/fields.def").read_text()
    return re.findall(r"^WF_FIELD\((\w+),\s*\w+,\s*(In|Out),", text, re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("trace")
    ap.add_argument("out")
    args = ap.parse_args()
    regs, header, rows = [], None, []
    for line in Path(args.trace).read_text().splitlines():
        m = re.match(r"#\s*reg\s+(\w+)\s*=\s*(-?\d+)", line)
        if m:
            regs.append(int(m.group(2)))
        elif line.startswith("#") or not line.strip():
            continue
        elif header is None:
            header = line.split(",")
        else:
            rows.append(line.split(","))
    names = [n for n, _ in fields()]
    ins = [n for n, d in fields() if d == "In"]
    if header[: len(names)] != names:
        sys.exit(f"trace_vectors: trace columns {header} are not fields.def's {names}")
    status_addr, ctrl_addr = len(regs), len(regs) + 1
    writes = list(enumerate(regs)) + [(ctrl_addr, 0), (status_addr, 0)]
    with open(args.out, "w") as f:
        f.write(f"{len(writes)}\n")
        f.writelines(f"{a} {v}\n" for a, v in writes)
        f.write(f"{len(rows)}\n")
        f.writelines(" ".join(r[: len(names)]) + "\n" for r in rows)
    print(f"trace_vectors: {len(regs)} registers, {len(rows)} records, {len(ins)} inputs -> {args.out}")


if __name__ == "__main__":
    main()
