#!/usr/bin/env python3
"""Switching activity of every net bit from a VCD of a gate-level simulation: toggles per clock cycle
and duty (fraction of time at 1), the two numbers OpenSTA's `set_power_activity` takes. Reads the VCD
(a file or `-`, a pipe), counts value changes bit by bit from its first time stamp (the values dumped
there are the starting values, not toggles). Writes "net activity duty" lines (net names as OpenSTA
spells them: `name[bit]`) and a summary line `# cycles C window_ns T`.

Speed: the gate-level VCD of wf_top holds about 50 million single-bit changes for 100 records (250 MB).
It is read whole and split at its time stamps; the single-bit changes of each time stamp are found by
a regular expression, and a VCD holds changes only, so each one is a toggle (rises and falls are
checked to alternate); only vectors (the ports) are compared bit by bit. A two-state simulation
(Verilator) is expected: x or z on a single-bit net is an error."""
import argparse
import re
import sys

UNITS_NS = {"s": 1e9, "ms": 1e6, "us": 1e3, "ns": 1.0, "ps": 1e-3, "fs": 1e-6}


def read_header(f, scope_name):
    """Reads up to $enddefinitions: the timescale (ns per tick) and id code -> [(name, width, lsb)] of
    the nets inside the scope (a simulator may split an escaped name `u_ahrs.n12` into scopes)."""
    ids = {}
    all_codes = set()
    scope = []
    timescale_ns = 1.0
    ts_tokens = []
    for raw in f:
        tok = raw.decode().split()
        if not tok:
            continue
        if tok[0] == "$timescale" or ts_tokens:
            ts_tokens += [t for t in tok if t not in ("$timescale", "$end")]
            if "$end" in tok:
                spec = "".join(ts_tokens)
                num = "".join(c for c in spec if c.isdigit())
                timescale_ns = float(num) * UNITS_NS[spec[len(num):]]
                ts_tokens = []
        elif tok[0] == "$scope":
            scope.append(tok[2])
        elif tok[0] == "$upscope":
            scope.pop()
        elif tok[0] == "$var":
            all_codes.add(tok[3].encode())
            if scope_name not in scope:
                continue
            inner = scope[scope.index(scope_name) + 1:]
            width, code, name = int(tok[2]), tok[3].encode(), ".".join(inner + [tok[4]])
            lsb = 0
            if len(tok) > 6 and tok[5].startswith("["):
                lsb = int(tok[5].strip("[]").split(":")[-1])
            ids.setdefault(code, []).append((name.lstrip("\\"), width, lsb))
        elif tok[0] == "$enddefinitions":
            break
    return timescale_ns, ids, all_codes


RISE = re.compile(rb"^1(\S+)", re.M)
FALL = re.compile(rb"^0(\S+)", re.M)
VECTOR = re.compile(rb"^[bB](\S+) (\S+)", re.M)
UNKNOWN = re.compile(rb"^[xzXZ]", re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("vcd")
    ap.add_argument("out")
    ap.add_argument("--period-ns", type=float, required=True, help="simulation clock period (ns)")
    ap.add_argument("--scope", default="dut", help="the scope whose nets are counted")
    args = ap.parse_args()
    f = sys.stdin.buffer if args.vcd == "-" else open(args.vcd, "rb")
    timescale_ns, ids, all_codes = read_header(f, args.scope)
    width = {c: names[0][1] for c, names in ids.items()}
    # Single-bit nets (every code of the file, those outside the scope are dropped at the end): the
    # value at the first time stamp, the number of rises and falls, and the sums of rise and fall
    # times (ticks, from the first time stamp). A VCD holds changes only, so every rise or fall after
    # the first time stamp is a toggle; the check at the end proves the rises and falls alternate.
    init = {}
    rises = dict.fromkeys(all_codes, 0)
    falls = dict.fromkeys(all_codes, 0)
    rise_t = dict.fromkeys(all_codes, 0)
    fall_t = dict.fromkeys(all_codes, 0)
    # Vectors (the ports): last value string, per-bit toggles and time at 1 (bit 0 = lsb), time of the
    # last change.
    lastv = {c: None for c in ids if width[c] > 1}
    togv = {c: [0] * width[c] for c in lastv}
    hiv = {c: [0] * width[c] for c in lastv}
    sincev = dict.fromkeys(lastv, 0)
    data = f.read()
    blocks = data.split(b"\n#")
    del data
    t0 = None
    t = 0
    for blk in blocks:
        head, _, body = blk.partition(b"\n")
        head = head.strip().lstrip(b"#")
        if not head or not head.isdigit():
            continue      # text before the first time stamp ($dumpvars and the like)
        t = int(head)
        if UNKNOWN.search(body):
            sys.exit(f"vcd_activity: {args.vcd}: x or z values at time {t} (a two-state simulation "
                     "was expected)")
        if t0 is None:
            t0 = t
            for code in RISE.findall(body):
                init[code] = 1
            for code in FALL.findall(body):
                init[code] = 0
            for code in sincev:
                sincev[code] = t
        else:
            dt = t - t0
            for code in RISE.findall(body):
                rises[code] += 1
                rise_t[code] += dt
            for code in FALL.findall(body):
                falls[code] += 1
                fall_t[code] += dt
        for val, code in VECTOR.findall(body):
            if code not in lastv:
                continue
            w = width[code]
            val = val.decode().lower()
            val = val.rjust(w, val[0] if val[0] in "xz" else "0")
            old = lastv[code]
            if old is not None:
                dv = t - sincev[code]
                tg, hi = togv[code], hiv[code]
                for i in range(w):
                    o = old[w - 1 - i]
                    if o == "1":
                        hi[i] += dv
                    if val[w - 1 - i] != o:
                        tg[i] += 1
            lastv[code] = val
            sincev[code] = t
    t_end = t
    span = t_end - (t0 or 0)
    window = span * timescale_ns
    cycles = window / args.period_ns
    with open(args.out, "w") as o:
        o.write(f"# cycles {cycles:.0f} window_ns {window:.0f}\n")
        for code, names in ids.items():
            w = width[code]
            if w == 1:
                v0 = init.get(code)
                d = rises[code] - falls[code]
                if v0 is None or d not in ((0, -1) if v0 else (0, 1)):
                    sys.exit(f"vcd_activity: {args.vcd}: net {names[0][0]} (code {code.decode()}): "
                             f"initial value {v0}, {rises[code]} rises, {falls[code]} falls do not "
                             "alternate")
                last = v0 + d
                hi_ticks = fall_t[code] - rise_t[code] + (span if last else 0)
                acts = [(rises[code] + falls[code], hi_ticks)]
            else:
                val = lastv[code] or "x" * w
                acts = [(togv[code][i], hiv[code][i] + (t_end - sincev[code] if val[w - 1 - i] == "1" else 0))
                        for i in range(w)]
            for i, (tg, hi_ticks) in enumerate(acts):
                act = tg / cycles if cycles else 0.0
                duty = hi_ticks * timescale_ns / window if window else 0.0
                for name, width_n, lsb in names:
                    net = f"{name}[{lsb + i}]" if width_n > 1 else name
                    o.write(f"{net} {act:.6g} {duty:.6g}\n")
    print(f"vcd_activity: {sum(width.values())} bits over {cycles:.0f} cycles -> {args.out}")


if __name__ == "__main__":
    main()
