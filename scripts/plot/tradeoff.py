#!/usr/bin/python3
"""Generates docs/tradeoff.md and its Pareto fronts (docs/tradeoff/*.png) from a sweep's merged table.

Usage: /usr/bin/python3 scripts/plot/tradeoff.py SWEEP_DIR [--out docs/tradeoff.md] [--png-dir docs/tradeoff]
                                                 [--title TEXT] [--note TEXT] [--command TEXT]

SWEEP_DIR is the output folder of `wcefuse sweep MANIFEST -o SWEEP_DIR` with the measures added_error and signoff
(docs/sweep.md); the script reads SWEEP_DIR/sweep.json (the numbers) and SWEEP_DIR/sweep.csv (the sticky status bits
by name). Per formats set: the worst added error over every point that applies (every scenario, every method), the
sticky status over exam_8h, and the set's sign-off (area, fmax, energy per sample, gate-level mismatches). The
recommended point is the cheapest in energy among the sets that meet the precision goals (sweep.json "goals") on every
point, with no sticky status over exam_8h and a sign-off with 0 gate-level mismatches; its gap to the silicon goals
([goals] of scripts/syn/signoff.toml) is stated. The script only reads and draws: every number comes from the sweep.
"""
import argparse
import csv
import json
import os
import pathlib
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
SIGNOFF_SETTINGS = REPO / "scripts" / "syn" / "signoff.toml"
LONG_RUN = "exam_8h"   # the scenario the overflow condition is judged on (the error model needs a long run)
DPI = 110              # resolution of the PNGs


def load(sweep_dir):
    """The sweep's rows (sweep.json points, with the status names of sweep.csv), its goals and its sign-offs."""
    doc = json.loads((sweep_dir / "sweep.json").read_text())
    names = {}
    with open(sweep_dir / "sweep.csv", newline="") as f:
        for row in csv.DictReader(f):
            names[row["id"]] = row["status"]
    rows = doc["points"]
    for r in rows:
        r["status_names"] = names.get(r["id"], "?")
    return rows, doc["goals"], {s["formats"]: s for s in doc.get("signoff", [])}


def summarize(rows, signoffs):
    """One summary per formats set, in the order the sets first appear (sweep.json is sorted by set)."""
    sets = {}
    for r in rows:
        s = sets.setdefault(r["formats"], {"name": r["formats"], "points": 0, "applies": 0, "met": 0,
                                           "mean": 0.0, "max": 0.0, "heading": 0.0, "scenarios": set(),
                                           "long_status": set(), "long_rows": 0, "long_samples": set()})
        s["points"] += 1
        s["scenarios"].add(r["scenario"])
        if not r["applies"]:
            continue
        s["applies"] += 1
        s["met"] += 1 if r["goals_met"] else 0
        s["mean"] = max(s["mean"], r["pos_mean_mm"])
        s["max"] = max(s["max"], r["pos_max_mm"])
        s["heading"] = max(s["heading"], r["heading_max_deg"])
        if r["scenario"] == LONG_RUN:
            s["long_rows"] += 1
            s["long_samples"].add(r["samples"])
            if r["status_names"] != "none":
                s["long_status"].update(r["status_names"].split())
    for s in sets.values():
        so = signoffs.get(s["name"])
        s["ge"] = so["ge"] if so else None
        s["fmax"] = so["fmax_mhz"] if so else None
        s["nj"] = so["energy_nj_per_sample"] if so else None
        s["mismatches"] = so["gate_level_mismatches"] if so else None
        s["samples"] = sorted({r["samples"] for r in rows if r["formats"] == s["name"]})
    return list(sets.values())


def qualifies(s):
    """Meets the precision goals on every point, no sticky status over exam_8h, an equal netlist with an energy."""
    return (s["applies"] > 0 and s["met"] == s["applies"] and s["long_rows"] > 0 and not s["long_status"]
            and s["mismatches"] == 0 and s["nj"] is not None)


def pareto(xs, ys):
    """Indices of the points no other point beats on both x and y (lower is better), by increasing x."""
    order = sorted(range(len(xs)), key=lambda k: (xs[k], ys[k]))
    front, best = [], float("inf")
    for k in order:
        if ys[k] < best:
            front.append(k)
            best = ys[k]
    return front


# Label offsets (points) tried in turn for neighbouring sets in the zoomed panel, so that sets of nearly
# the same cost and error do not write their names over each other.
LABEL_OFFSETS = [(4, 3), (4, -9), (-4, 3), (-4, -9)]


def draw_sets(ax, pts, xs, ys, ok, labelled):
    """The sets as points (green: every goal met, red: a goal missed), the names of those in `labelled`."""
    ax.scatter(xs[ok], ys[ok], c="tab:green", label="meets every goal", zorder=3)
    ax.scatter(xs[~ok], ys[~ok], c="tab:red", marker="x", label="misses a goal", zorder=3)
    order = sorted((k for k in range(len(pts)) if labelled[k]), key=lambda k: (xs[k], ys[k]))
    for n, k in enumerate(order):
        dx, dy = LABEL_OFFSETS[n % len(LABEL_OFFSETS)]
        ax.annotate(pts[k]["name"], (xs[k], ys[k]), textcoords="offset points", xytext=(dx, dy), fontsize=6,
                    ha="left" if dx > 0 else "right")


def plot_front(sets, key, xlabel, x_goal, x_goal_label, goal_mm, path, scale=1.0):
    """Worst max added error vs a cost (GE or nJ/sample) per set, the Pareto front and the goals, as a PNG:
    the whole range with the goal (left), and the sets' own range with every name (right)."""
    pts = [s for s in sets if s[key] is not None]
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [1, 1.4]})
    if pts:
        xs = np.array([s[key] * scale for s in pts])
        ys = np.array([max(s["max"], 1e-9) for s in pts])  # log axis: an exact zero drawn at 1e-9 mm
        ok = np.array([qualifies(s) for s in pts])
        front = pareto(list(xs), list(ys))
        on_front = np.zeros(len(pts), dtype=bool)
        on_front[front] = True
        draw_sets(ax, pts, xs, ys, ok, on_front | ~ok)
        draw_sets(zoom, pts, xs, ys, ok, np.ones(len(pts), dtype=bool))
        for a in (ax, zoom):
            a.step(xs[front], ys[front], where="post", c="tab:blue", lw=1, label="Pareto front")
        pad = 0.02 * (xs.max() - xs.min() or xs.max())
        zoom.set_xlim(xs.min() - 3 * pad, xs.max() + 3 * pad)
        zoom.set_title("the sets' range, every set named", fontsize=8)
    ax.axhline(goal_mm, c="grey", ls="--", lw=0.8, label=f"max added error goal {goal_mm} mm")
    zoom.axhline(goal_mm, c="grey", ls="--", lw=0.8)
    ax.axvline(x_goal, c="grey", ls=":", lw=0.8, label=x_goal_label)
    ax.set_title("with the goal (names: the front and the misses)", fontsize=8)
    for a in (ax, zoom):
        a.set_yscale("log")
        a.set_xlabel(xlabel)
        a.grid(True, which="both", lw=0.3)
    ax.set_ylabel("worst max added position error (mm)")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, metadata={"Software": None})
    plt.close(fig)


def fmt(v, digits):
    return "–" if v is None else f"{v:.{digits}f}"


def page(sets, goals, silicon_goals, sweep_dir, png_rel, args):
    L = [f"# {args.title}", ""]
    L.append("Generated by `/usr/bin/python3 scripts/plot/tradeoff.py` from a sweep's `sweep.json` (do not edit by hand; "
             "docs/sweep.md for the sweep, docs/precision.md for the added error, docs/silicon.md for the sign-off).")
    L.append("")
    if args.note:
        L += [args.note, ""]
    if args.command:
        L += ["The run:", "", "```sh", args.command, "```", ""]
    samples = sorted({n for s in sets for n in s["samples"]})
    L.append(f"Samples per scenario: {', '.join(map(str, samples))} (max_samples of the manifest; 50 samples = 1 s).")
    L.append("")
    L.append(f"Precision goals per point (sweep.json): mean added position error ≤ {goals['pos_mean_mm']} mm, "
             f"max ≤ {goals['pos_max_mm']} mm, heading ≤ {goals['heading_max_deg']}°, no sticky status bit. "
             f"Silicon goals (scripts/syn/signoff.toml): ≤ {silicon_goals['max_kge']} kGE, "
             f"≤ {silicon_goals['max_nj_per_sample']} nJ/sample.")
    L.append("")
    L.append("## Per formats set")
    L.append("")
    long_samples = sorted({n for s in sets for n in s["long_samples"]})
    L.append("Worst over every point of the set that applies (every scenario, every method); "
             f"{LONG_RUN} status: the sticky bits over its rows"
             + (f" ({', '.join(map(str, long_samples))} samples)" if long_samples else "")
             + ". Sign-off: the set's gate-level flow (0 mismatches: the netlist equals the model for that set).")
    L.append("")
    L.append("| set | points (apply) | goals met | mean mm | max mm | heading max deg | "
             f"{LONG_RUN} status | GE | fmax MHz | nJ/sample | mismatches |")
    L.append("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|")
    for s in sets:
        long = ("not in sweep" if s["long_rows"] == 0 else
                (" ".join(sorted(s["long_status"])) if s["long_status"] else "none"))
        L.append(f"| {s['name']} | {s['points']} ({s['applies']}) | {s['met']}/{s['applies']} | {s['mean']:.6f} | "
                 f"{s['max']:.6f} | {s['heading']:.6f} | {long} | {fmt(s['ge'], 1)} | {fmt(s['fmax'], 3)} | "
                 f"{fmt(s['nj'], 4)} | {'–' if s['mismatches'] is None else s['mismatches']} |")
    L.append("")
    L.append("## Pareto fronts")
    L.append("")
    L.append("Worst max added position error of each set against its area and its energy per sample; the front joins "
             "the sets no other set beats on both.")
    L.append("")
    L.append(f"![added error vs area]({png_rel}/error_vs_ge.png)")
    L.append("")
    L.append(f"![added error vs energy]({png_rel}/error_vs_nj.png)")
    L.append("")
    L.append("## Recommended point")
    L.append("")
    cands = [s for s in sets if qualifies(s)]
    if not cands:
        L.append("No set qualifies: none meets the precision goals on every point with no sticky status over "
                 f"{LONG_RUN} and a signed-off netlist equal to the model.")
        missing_long = [s["name"] for s in sets if s["long_rows"] == 0]
        if missing_long:
            L.append(f"({LONG_RUN} is not in this sweep for: {', '.join(missing_long)}; the overflow condition "
                     "cannot be judged without it.)")
    else:
        best = min(cands, key=lambda s: (s["nj"], s["ge"], s["name"]))
        L.append(f"**{best['name']}**: the least energy per sample among the {len(cands)} set(s) that qualify — "
                 f"{best['nj']:.4f} nJ/sample, {best['ge']:.1f} GE, fmax {best['fmax']:.3f} MHz; worst added "
                 f"error mean {best['mean']:.6f} mm, max {best['max']:.6f} mm, heading {best['heading']:.6f}°.")
        L.append("")
        gap_ge = best["ge"] / 1e3 - silicon_goals["max_kge"]
        gap_nj = best["nj"] - silicon_goals["max_nj_per_sample"]
        L.append(f"Gap to the silicon goals: area {best['ge'] / 1e3:.1f} kGE against {silicon_goals['max_kge']} kGE "
                 f"({'met' if gap_ge <= 0 else f'{gap_ge:+.1f} kGE over'}), energy {best['nj']:.4f} nJ/sample against "
                 f"{silicon_goals['max_nj_per_sample']} ({'met' if gap_nj <= 0 else f'{gap_nj:+.4f} nJ over'}).")
    L.append("")
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sweep_dir", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, default=REPO / "docs" / "tradeoff.md")
    ap.add_argument("--png-dir", type=pathlib.Path, default=None, help="default: OUT's folder / tradeoff")
    ap.add_argument("--title", default="Power / precision trade-off")
    note = ap.add_mutually_exclusive_group()
    note.add_argument("--note", default="", help="a paragraph under the title (e.g. what run this is)")
    note.add_argument("--note-file", type=pathlib.Path, default=None,
                      help="the text under the title from a Markdown file (a study's committed findings)")
    ap.add_argument("--command", default="", help="the command that made the sweep, shown on the page")
    args = ap.parse_args()
    if args.note_file is not None:
        if not args.note_file.is_file():
            sys.exit(f"tradeoff: --note-file {args.note_file}: no such file")
        args.note = args.note_file.read_text().strip()
    png_dir = args.png_dir or args.out.parent / args.out.stem
    if not (args.sweep_dir / "sweep.json").exists():
        sys.exit(f"tradeoff: {args.sweep_dir / 'sweep.json'}: no such file (run `wcefuse sweep` first)")
    rows, goals, signoffs = load(args.sweep_dir)
    silicon_goals = tomllib.loads(SIGNOFF_SETTINGS.read_text())["goals"]
    sets = summarize(rows, signoffs)
    png_dir.mkdir(parents=True, exist_ok=True)
    plot_front(sets, "ge", "area (kGE)", silicon_goals["max_kge"], f"area goal {silicon_goals['max_kge']:g} kGE",
               goals["pos_max_mm"], png_dir / "error_vs_ge.png", scale=1e-3)
    plot_front(sets, "nj", "energy per sample (nJ)", silicon_goals["max_nj_per_sample"],
               f"energy goal {silicon_goals['max_nj_per_sample']:g} nJ/sample", goals["pos_max_mm"],
               png_dir / "error_vs_nj.png")
    png_rel = os.path.relpath(png_dir, args.out.parent)
    args.out.write_text(page(sets, goals, silicon_goals, args.sweep_dir, png_rel, args))
    print(f"tradeoff: wrote {args.out} and {png_dir}/error_vs_ge.png, error_vs_nj.png ({len(sets)} sets)")


if __name__ == "__main__":
    main()
