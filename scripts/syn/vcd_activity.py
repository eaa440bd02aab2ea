#!/usr/bin/env python3
"""Switching activity of every net bit from a VCD of a gate-level simulation: toggles per clock cycle
and duty (fraction of time at 1), the two numbers OpenSTA's `set_power_activity` takes. Reads the VCD
as a stream (a pipe is fine), counts value changes bit by bit from the first time stamp at or after
--start (ns). Writes "net activity duty" lines (net names as OpenSTA spells them: `name[bit]`) and a
summary line `# cycles C window_ns T`."""
import argparse
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("vcd")
    ap.add_argument("out")
    ap.add_argument("--period-ns", type=float, required=True, help="simulation clock period (ns)")
    ap.add_argument("--scope", default="dut", help="the scope whose nets are counted")
    args = ap.parse_args()
    f = sys.stdin if args.vcd == "-" else open(args.vcd)
    ids = {}        # id code -> list of (name, width)
    scope = []
    timescale_ns = 1.0
    units = {"s": 1e9, "ms": 1e6, "us": 1e3, "ns": 1.0, "ps": 1e-3, "fs": 1e-6}
    header = True
    ts_tokens = []
    for line in f:
        if not header:
            break
        tok = line.split()
        if not tok:
            continue
        if tok[0] == "$timescale" or ts_tokens:
            ts_tokens += [t for t in tok if t not in ("$timescale", "$end")]
            if "$end" in tok:
                spec = "".join(ts_tokens)
                num = "".join(c for c in spec if c.isdigit())
                timescale_ns = float(num) * units[spec[len(num):]]
                ts_tokens = []
        elif tok[0] == "$scope":
            scope.append(tok[2])
        elif tok[0] == "$upscope":
            scope.pop()
        elif tok[0] == "$var" and args.scope in scope:
            # Nets inside the scope; a simulator may split an escaped name `u_ahrs.n12` into scopes.
            inner = scope[scope.index(args.scope) + 1:]
            width, code, name = int(tok[2]), tok[3], ".".join(inner + [tok[4]])
            lsb = 0
            if len(tok) > 6 and tok[5].startswith("["):
                rng = tok[5].strip("[]").split(":")
                lsb = int(rng[-1])
            name = name.lstrip("\\")
            ids.setdefault(code, []).append((name, width, lsb))
        elif tok[0] == "$enddefinitions":
            header = False
    last = {c: None for c in ids}
    toggles = {c: [0] * ids[c][0][1] for c in ids}
    high_time = {c: [0.0] * ids[c][0][1] for c in ids}
    since = {c: 0.0 for c in ids}   # time of the last change (ns)
    t = 0.0
    t0 = None

    def change(code, val):
        old = last[code]
        w = ids[code][0][1]
        val = val.rjust(w, val[0] if val[0] in "xz" else "0")
        if old is not None and t0 is not None:
            dt = t - since[code]
            tg, hi = toggles[code], high_time[code]
            for i in range(w):
                o = old[w - 1 - i]
                if o == "1":
                    hi[i] += dt
                if val[w - 1 - i] != o:
                    tg[i] += 1
        last[code] = val
        since[code] = t

    for line in f:
        c0 = line[0]
        if c0 == "#":
            t = int(line[1:]) * timescale_ns
            if t0 is None:
                t0 = t
                for code in since:
                    since[code] = t
        elif c0 in "01xzXZ":
            code = line[1:].strip()
            if code in last:
                change(code, line[0].lower())
        elif c0 in "bB":
            val, code = line[1:].split()
            if code in last:
                change(code, val.lower())
    window = t - (t0 or 0.0)
    cycles = window / args.period_ns
    with open(args.out, "w") as o:
        o.write(f"# cycles {cycles:.0f} window_ns {window:.0f}\n")
        for code, names in ids.items():
            w = names[0][1]
            val = last[code] or "x" * w
            for i in range(w):
                hi = high_time[code][i] + (t - since[code] if val[w - 1 - i] == "1" else 0.0)
                act = toggles[code][i] / cycles if cycles else 0.0
                duty = hi / window if window else 0.0
                for name, width, lsb in names:
                    net = f"{name}[{lsb + i}]" if width > 1 else name
                    o.write(f"{net} {act:.6g} {duty:.6g}\n")
    print(f"vcd_activity: {sum(n[0][1] for n in ids.values())} bits over {cycles:.0f} cycles -> {args.out}")


if __name__ == "__main__":
    main()
