#!/usr/bin/env python3
"""Power of the mapped netlist from simulated switching activity (docs/silicon.md, "How the figures are
made"): per instance P = P_idle + a * (P_unit - P_idle) for internal and switching power, where P_idle
and P_unit are OpenSTA's per-instance reports at 0 and at 1 toggle per clock cycle on every output
(scripts/syn/sta_power.tcl) and a is the measured toggles per cycle of the instance's output net
(scripts/syn/vcd_activity.py; the mean over both outputs of a full or half adder). Leakage is the
liberty's cell leakage. Writes JSON: design totals and per-block sums in W, and the activity coverage."""
import argparse
import json
import re
from collections import defaultdict

OUTPUT_PINS = ("Y", "Q", "YC", "YS")


def reports(log):
    """{run: {instance: (internal, switching, leakage)}} from the sta_power.tcl log."""
    runs, cur = {}, None
    row = re.compile(r"^\s*(-?\d\S*e[-+]\d+)\s+(-?\S+)\s+(-?\S+)\s+(-?\S+)\s+(\S+)\s*$")
    for line in log.splitlines():
        m = re.match(r"^wf_power_run (\w+)", line)
        if m:
            cur = runs.setdefault(m.group(1), {})
            continue
        m = row.match(line)
        if m and cur is not None:
            cur[m.group(5)] = tuple(float(m.group(k)) for k in (1, 2, 3))
    return runs


def net_name(s):
    """A netlist connection (`\\u_mul.a_i [3]`, `n12`, `q_o[1]`) as vcd_activity.py spells nets."""
    s = s.strip()
    if s.startswith("\\"):
        m = re.match(r"\\(\S+)\s*(\[\d+\])?$", s)
        return m.group(1) + (m.group(2) or "")
    return s.replace(" ", "")


def outputs(netlist):
    """{instance: [output net names]} of every cell instance of a flattened netlist."""
    out = {}
    for m in re.finditer(r"^\s*(\w+)\s+(\\\S+|\w+)\s*\((.*?)\);", open(netlist).read(), re.M | re.S):
        nets = [net_name(p.group(2)) for p in re.finditer(r"\.(\w+)\(([^()]*)\)", m.group(3))
                if p.group(1) in OUTPUT_PINS]
        if nets:
            out[m.group(2).lstrip("\\")] = nets
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("sta_log")
    ap.add_argument("netlist")
    ap.add_argument("activity")
    ap.add_argument("area_json", help="area.json of netlist_area.py (instance to block)")
    ap.add_argument("out")
    args = ap.parse_args()
    runs = reports(open(args.sta_log).read())
    idle, unit = runs["idle"], runs["unit"]
    act = {}
    for line in open(args.activity):
        if line.startswith("#") or not line.strip():
            continue
        net, a, _ = line.split()
        act[net] = float(a)
    block_of = {i: b for b, names in json.load(open(args.area_json))["instances"].items() for i in names}
    outs = outputs(args.netlist)
    total = [0.0, 0.0, 0.0]
    blocks = defaultdict(lambda: [0.0, 0.0, 0.0])
    missing = 0
    for inst, p0 in idle.items():
        p1 = unit.get(inst, p0)
        nets = outs.get(inst, [])
        seen = [act[n] for n in nets if n in act]
        if nets and not seen:
            missing += 1
        a = sum(seen) / len(seen) if seen else 0.0
        p = [p0[0] + a * (p1[0] - p0[0]), p0[1] + a * (p1[1] - p0[1]), p0[2]]
        b = block_of.get(inst, "glue")
        for k in range(3):
            total[k] += p[k]
            blocks[b][k] += p[k]
    res = {"internal_w": total[0], "switching_w": total[1], "leakage_w": total[2], "total_w": sum(total),
           "blocks_w": {b: sum(v) for b, v in blocks.items()}, "instances": len(idle),
           "instances_without_activity": missing}
    json.dump(res, open(args.out, "w"), indent=1)
    print(f"power_from_activity: {sum(total) * 1e6:.3f} uW (internal {total[0] * 1e6:.3f}, switching "
          f"{total[1] * 1e6:.3f}, leakage {total[2] * 1e6:.3f}); {missing} of {len(idle)} instances "
          "without simulated activity (counted at 0 toggles)")


if __name__ == "__main__":
    main()
