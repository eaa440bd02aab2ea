#!/usr/bin/env python3
"""Area of a flattened gate netlist per block: cells, um^2, gate equivalents (NAND2X1 = 1 GE) and flops,
grouped by the first component of each instance's hierarchical name (Yosys `flatten` names a cell
`u_block.sub._123_`). Writes JSON: {"blocks": {name: {...}}, "total": {...}, "instances": {block: [names]}}.
"""
import argparse
import json
import re
from collections import defaultdict




def liberty_cells(path):
    """{cell: (area um^2, is_flop)} from a liberty file."""
    text = open(path).read()
    cells = {}
    for m in re.finditer(r"\bcell\s*\(\s*\"?(\w+)\"?\s*\)\s*\{", text):
        body = text[m.end(): m.end() + 4000]
        nxt = re.search(r"\bcell\s*\(", body)
        body = body[: nxt.start()] if nxt else body
        area = re.search(r"\barea\s*:\s*([0-9.]+)", body)
        cells[m.group(1)] = (float(area.group(1)) if area else 0.0, re.search(r"\bff\s*\(", body) is not None)
    return cells


def block_of(inst, blocks):
    """The block an instance belongs to: its first hierarchy component mapped by `blocks`, else 'glue'."""
    head = inst.lstrip("\\").split(".")[0]
    for prefix, name in blocks:
        if head == prefix or (prefix.endswith("*") and head.startswith(prefix[:-1])):
            return name
    return "glue"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("netlist")
    ap.add_argument("liberty")
    ap.add_argument("out")
    ap.add_argument("--ge-cell", default="NAND2X1", help="the cell one gate equivalent is")
    ap.add_argument("--block", action="append", default=[], metavar="PREFIX=NAME",
                    help="instance prefix (trailing * allowed) to block name")
    args = ap.parse_args()
    lib = liberty_cells(args.liberty)
    blocks = [tuple(b.split("=", 1)) for b in args.block]
    ge_area = lib[args.ge_cell][0]
    acc = defaultdict(lambda: {"cells": 0, "area_um2": 0.0, "flops": 0, "by_type": defaultdict(int)})
    insts = defaultdict(list)
    for m in re.finditer(r"^\s*(\w+)\s+(\\\S+|\w+)\s*\(", open(args.netlist).read(), re.M):
        cell, inst = m.group(1), m.group(2)
        if cell not in lib:
            continue
        b = block_of(inst, blocks)
        a = acc[b]
        a["cells"] += 1
        a["area_um2"] += lib[cell][0]
        a["flops"] += int(lib[cell][1])
        a["by_type"][cell] += 1
        insts[b].append(inst.lstrip("\\"))
    total = {"cells": 0, "area_um2": 0.0, "flops": 0}
    out = {"blocks": {}, "ge_cell": args.ge_cell, "ge_area_um2": ge_area}
    for b, a in acc.items():
        a["ge"] = a["area_um2"] / ge_area
        a["by_type"] = dict(sorted(a["by_type"].items()))
        out["blocks"][b] = a
        for k in total:
            total[k] += a[k]
    total["ge"] = total["area_um2"] / ge_area
    out["total"] = total
    out["instances"] = insts
    json.dump(out, open(args.out, "w"), indent=1)
    print(f"netlist_area: {total['cells']} cells, {total['area_um2']:.0f} um^2, {total['ge']:.0f} GE, "
          f"{total['flops']} flops")


if __name__ == "__main__":
    main()
