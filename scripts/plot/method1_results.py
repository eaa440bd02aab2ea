#!/usr/bin/python3
"""Regenerates docs/results-method1.md and docs/results-method1/*.png (Method 1 on the simulated testbed).

Usage: /usr/bin/python3 scripts/plot/method1_results.py [--bin build/bin] [--sim-bin DIR] [--out /tmp/wf-method1-results]

For each scenario: `wcefuse simulate`, then `wcefuse localize --method odometry-imu` with the hardware AHRS,
Madgwick and the thesis's Kalman AHRS, all with the calibration that `wcefuse calibrate` fits on the calib_rotation run:
every scenario names the bench's one device (`device_seed`, docs/testbed.md), so that is the same simulated IMU, and
`wcefuse localize` refuses a calibration of another device. Start point and frame are aligned with the truth through --config
(start_position_mm = first lumen truth sample, frame_yaw_deg = the scenario's magnetic declination).
Every number in the tables comes from `wcefuse evaluate` (golden/experiments/eval: one matching rule, one set
of statistics, one heading-error formula; docs/evaluation.md); this script only runs the commands, draws
and writes the page.
"""
import argparse
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STARTUP_S = 3.0  # heading RMS is taken after the AHRS start-up ramp ([ahrs] initialisation_period_s)

# scenario, kind, thesis value (text), thesis number for the comparison column
SCENARIOS = [
    ("line_150mm", "line", "3 % distance error (Fig 4.4)", 3.0),
    ("line_300mm", "line", "3.1 % (Fig 4.4)", 3.1),
    ("line_600mm", "line", "3.71 % (Fig 4.4)", 3.71),
    ("line_600mm_disturbed", "line", "line_600mm beside magnetized steel (not in the thesis)", None),
    ("peristalsis_150mm", "line", "≈ 7.4 % (Fig 4.7)", 7.4),
    ("speed_5mm_s", "speed", "tracked (Fig 4.5)", None),
    ("speed_10mm_s", "speed", "tracked", None),
    ("speed_20mm_s", "speed", "tracked", None),
    ("speed_30mm_s", "speed", "tracked", None),
    ("speed_40mm_s", "speed", "tracked", None),
    ("speed_50mm_s", "speed", "tracked", None),
    ("speed_60mm_s", "speed", "tracked", None),
    ("speed_70mm_s", "speed", "tracked up to 7 cm/s (Fig 4.5)", None),
    ("relative_motion_m1", "still", "a single point, no false motion (Fig 4.8)", None),
    ("l_shape", "track", "curved corner, drift (Fig 4.10)", None),
    ("tracks_3d_1", "track", "odometry mean 8.2 mm (Fig 6.6)", 8.2),
    ("tracks_3d_2", "track", "odometry mean 8.2 mm (Fig 6.6)", 8.2),
    ("tracks_3d_3", "track", "odometry mean 8.2 mm (Fig 6.6)", 8.2),
    ("tracks_3d_4", "track", "odometry mean 8.2 mm (Fig 6.6)", 8.2),
    ("calib_rotation", "calib", "calibration rotations (section 3.3)", None),
]
ALGORITHMS = ("hardware", "madgwick", "kalman")
ALGORITHM_NAMES = {"hardware": "hardware (x-io Fusion)", "madgwick": "Madgwick", "kalman": "Kalman (the thesis's)"}


# Rows of the cost table in docs/method1.md ("What each filter costs"), the one place the hand counts live.
COST_TABLE_ROWS = {"hardware": "hardware AHRS", "madgwick": "Madgwick", "kalman": "Kalman"}


def ops_per_sample(method1_doc):
    """Operations per update of each filter, as docs/method1.md's cost table states them."""
    rows = {}
    for line in method1_doc.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 2:
            rows[cells[0]] = cells[1]
    missing = [name for name in COST_TABLE_ROWS.values() if name not in rows]
    if missing:
        sys.exit(f"{method1_doc}: the cost table has no row for {', '.join(missing)}")
    return {a: rows[name] for a, name in COST_TABLE_ROWS.items()}


def run(cmd):
    """Runs a command, failing loudly with its output."""
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{r.stdout}\n{r.stderr}")
    return r.stdout


def read_csv(path):
    """CSV -> dict of column name -> numpy array."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]]) if len(rows) > 1 else np.zeros((0, len(head)))
    return {h: data[:, i] for i, h in enumerate(head)}


def evaluated(exe, run_dir, track_file):
    """golden/eval's figures of one Method 1 track (lumen frame, heading after the start-up ramp)."""
    report = track_file + ".report.json"
    run([exe, "evaluate", run_dir, track_file, "--frame", "lumen", "--heading-after", repr(STARTUP_S),
         "--report", report])
    with open(report) as f:
        t = json.load(f)["tracks"][0]
    return {
        "mean_mm": t["error_lumen"]["mean_mm"],
        "max_mm": t["error_lumen"]["max_mm"],
        "final_mm": t["final_error_mm"],
        "drift_pct": t["drift_percent"],
        "net_mm": t["net_distance_mm"],
        "distance_error_pct": t["distance_error_pct"],
        "path_scale_pct": t["path_scale_pct"],
        "max_excursion_mm": t["max_excursion_mm"],
        "heading_rms_deg": t["heading_error"]["rms_deg"],
        "heading_max_deg": t["heading_error"]["max_deg"],
    }


def drawn(truth, track):
    """Curves for the plots only (the truth interpolated at the track's times); no table uses them."""
    t = track["t_s"]
    p_true = np.stack([np.interp(t, truth["t_s"], truth[f"lumen_{a}_mm"]) for a in "xyz"], axis=1)
    p_est = np.stack([track[f"{a}_mm"] for a in "xyz"], axis=1)
    return {"p_true": p_true, "p_est": p_est, "t": t, "err": np.linalg.norm(p_est - p_true, axis=1)}


def cell(v, fmt):
    """A figure of the report, or – where golden/eval leaves it undefined (null)."""
    return "–" if v is None else format(v, fmt)


def plot(name, hw, madg, path):
    """Estimate vs truth in 3D plus the error over time (like Fig 4.11)."""
    fig = plt.figure(figsize=(10, 4.2))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    pt, pe, pm = hw["p_true"], hw["p_est"], madg["p_est"]
    ax.plot(pt[:, 0], pt[:, 1], pt[:, 2], "k--", label="truth (lumen frame)")
    ax.plot(pe[:, 0], pe[:, 1], pe[:, 2], "b-", label="Method 1, hardware AHRS")
    ax.plot(pm[:, 0], pm[:, 1], pm[:, 2], "r:", label="Method 1, Madgwick")
    ax.set_xlabel("x mm")
    ax.set_ylabel("y mm")
    ax.set_zlabel("z mm")
    ax.set_title(name)
    ax.legend(fontsize=7, loc="upper left")
    # equal-ish axes so a straight line looks straight
    span = max(np.ptp(pt, axis=0).max(), np.ptp(pe, axis=0).max(), 1.0) / 2
    c = (pt.max(axis=0) + pt.min(axis=0)) / 2
    ax.set_xlim(c[0] - span, c[0] + span)
    ax.set_ylim(c[1] - span, c[1] + span)
    ax.set_zlim(c[2] - span, c[2] + span)
    ax2 = fig.add_subplot(1, 2, 2)
    ax2.plot(hw["t"], hw["err"], "b-", label="hardware AHRS")
    ax2.plot(madg["t"], madg["err"], "r:", label="Madgwick")
    ax2.set_xlabel("t s")
    ax2.set_ylabel("position error mm")
    ax2.grid(True, alpha=0.3)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def scenario_facts(scenario_path):
    """(magnetic declination in deg, capsule carries the Method 2 magnet)."""
    with open(scenario_path, "rb") as f:
        sc = tomllib.load(f)
    amb = sc.get("sensors", {}).get("ambient", {})
    capsule = sc.get("capsule", {})
    # A Method 1 capsule carries no magnet; the Method 2 capsule (the default kind) carries one unless told.
    has_magnet = capsule.get("magnet", capsule.get("kind", "method2") != "method1")
    return math.degrees(amb.get("declination_rad", 0.0)), bool(has_magnet)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--sim-bin", default=None, help="folder of the wcefuse used for `simulate` (default --bin)")
    ap.add_argument("--out", default="/tmp/wf-method1-results")
    a = ap.parse_args()
    exe = os.path.join(a.bin, "wcefuse")
    sim = os.path.join(a.sim_bin or a.bin, "wcefuse")
    os.makedirs(a.out, exist_ok=True)
    figdir = os.path.join(REPO, "docs", "results-method1")
    os.makedirs(figdir, exist_ok=True)

    # The bench's calibration: calib_rotation as committed, the device every scenario names.
    calib_run = os.path.join(a.out, "calib_rotation_calibration")
    run([sim, "simulate", os.path.join(REPO, "golden", "scenarios", "calib_rotation.toml"), "-o", calib_run,
         "--force", "-q"])
    cal = os.path.join(a.out, "calibration.toml")
    cal_text = run([exe, "calibrate", calib_run, "-o", cal, "--belt-samples", "0"]).replace(cal, "calibration.toml")

    results = []
    for name, kind, thesis_text, thesis_num in SCENARIOS:
        scen = os.path.join(REPO, "golden", "scenarios", name + ".toml")
        rd = os.path.join(a.out, name)
        run([sim, "simulate", scen, "-o", rd, "--force"])
        truth = read_csv(os.path.join(rd, "truth.csv"))
        start = [truth[f"lumen_{c}_mm"][0] for c in "xyz"]
        decl, has_magnet = scenario_facts(scen)
        # With the magnet inside, the IMU magnetometer is clipped: yaw comes from the truth at t = 3 s.
        h3 = [float(np.interp(STARTUP_S, truth["t_s"], truth[f"h{c}"])) for c in "xyz"]
        tracks = {}
        for algo in ALGORITHMS:
            cfg = os.path.join(rd, f"m1_{algo}.toml")
            with open(cfg, "w") as f:
                f.write(f'[ahrs]\nalgorithm = "{algo}"\n[odometry]\n')
                f.write(f"start_position_mm = [{start[0]!r}, {start[1]!r}, {start[2]!r}]\n")
                f.write(f"frame_yaw_deg = {decl!r}\n")
                if has_magnet:
                    f.write(f"start_heading = [{h3[0]!r}, {h3[1]!r}, {h3[2]!r}]\n")
            out = os.path.join(rd, f"track_odometry-imu-{algo}_float.csv")
            run([exe, "localize", rd, "--method", "odometry-imu", "--config", cfg, "--calibration", cal, "-o", out, "-q"])
            tracks[algo] = evaluated(exe, rd, out)
            tracks[algo]["curves"] = drawn(truth, read_csv(out))
        if kind != "calib":  # the calibration run is in the AHRS table only
            plot(name, tracks["hardware"]["curves"], tracks["madgwick"]["curves"], os.path.join(figdir, name + ".png"))
        results.append((name, kind, thesis_text + (" †" if has_magnet else ""), thesis_num, tracks))
        print(f"{name}: mean {cell(tracks['hardware']['mean_mm'], '.2f')} mm, heading RMS "
              f"{cell(tracks['hardware']['heading_rms_deg'], '.3f')} / {cell(tracks['madgwick']['heading_rms_deg'], '.3f')} deg")

    write_md(results, cal_text, ops_per_sample(pathlib.Path(REPO) / "docs" / "method1.md"))


def runs_of(results, kinds):
    """(name, kind, thesis text, hardware-AHRS figures, Madgwick figures) of the results of these kinds."""
    for name, kind, thesis_text, _, tr in results:
        if kind in kinds:
            yield name, kind, thesis_text, tr["hardware"], tr["madgwick"]


def write_md(results, cal_text, ops):
    lines = []
    w = lines.append
    w("# Method 1 results (IMU heading × side-wall camera odometry)")
    w("")
    w("Generated by `/usr/bin/python3 scripts/plot/method1_results.py` (needs `build/bin/wcefuse`); do not edit.")
    w("Each scenario is simulated (`wcefuse simulate`, scenario seed), then localized with")
    w("`wcefuse localize --method odometry-imu` using the hardware AHRS and, for comparison, Madgwick, both with")
    w("the calibration fitted by `wcefuse calibrate` on the `calib_rotation` run: every scenario names the bench's")
    w("one device (`[scenario] device_seed`, docs/testbed.md), so it is the same simulated IMU. The estimate starts at the")
    w("first lumen-frame truth point; errors are against the lumen-frame truth at the same time, every figure")
    w("from `wcefuse evaluate --frame lumen --heading-after 3` (golden/experiments/eval, docs/evaluation.md).")
    w("")
    w("Camera error budget of the simulator (golden/testbed/cameras.hpp): per-camera scale error 3 % RMS drawn")
    w("once, slip 1 % ± 1 %, count noise 0.2 RMS, int8 clipping. The effective camera scale error of each run")
    w("is the column *path scale* = estimated path length / true path length − 1.")
    w("")
    w("† The scenario's capsule carries the Method 2 magnet (NdFeB at 12 mm from the AK8963), which clips the")
    w("IMU magnetometer at full scale: Method 1 then runs on gyro and accelerometer only (clipped samples are")
    w("not used), and its yaw is aligned once with the truth heading at t = 3 s (`[odometry] start_heading`).")
    w("")
    w("## Distance error on straight lines, peristalsis and speeds")
    w("")
    w("Distance error (`distance_error_pct`): final error over the net distance from start to end, on lines and")
    w("peristalsis; the speed runs go forth and back (net distance near zero), so they show the path scale")
    w("(`path_scale_pct`: estimated over true path length, − 1) only.")
    w("")
    w("| scenario | thesis | distance error (ours) | net distance mm | final error mm | path scale | heading RMS hw / Madgwick ° |")
    w("|---|---|---|---|---|---|---|")
    for name, kind, thesis_text, h, m in runs_of(results, ("line", "speed")):
        derr = "–" if kind == "speed" else cell(h["distance_error_pct"], ".2f") + " %"
        w(f"| {name} | {thesis_text} | {derr} | {cell(h['net_mm'], '.1f')} | {cell(h['final_mm'], '.2f')} | "
          f"{cell(h['path_scale_pct'], '+.2f')} % | {cell(h['heading_rms_deg'], '.3f')} / {cell(m['heading_rms_deg'], '.3f')} |")
    w("")
    w("## Relative (gut) motion")
    w("")
    w("| scenario | thesis | largest excursion of the estimate (ours) | heading RMS hw / Madgwick ° |")
    w("|---|---|---|---|")
    for name, _, thesis_text, h, m in runs_of(results, ("still",)):
        w(f"| {name} | {thesis_text} | {cell(h['max_excursion_mm'], '.3f')} mm (Madgwick {cell(m['max_excursion_mm'], '.3f')} mm) | "
          f"{cell(h['heading_rms_deg'], '.3f')} / {cell(m['heading_rms_deg'], '.3f')} |")
    w("")
    w("## Tracks")
    w("")
    w("| scenario | thesis | mean / max / final error mm (hw) | mean error mm (Madgwick) | final error % of path | heading RMS hw / Madgwick ° |")
    w("|---|---|---|---|---|---|")
    for name, _, thesis_text, h, m in runs_of(results, ("track",)):
        w(f"| {name} | {thesis_text} | {cell(h['mean_mm'], '.2f')} / {cell(h['max_mm'], '.2f')} / {cell(h['final_mm'], '.2f')} | "
          f"{cell(m['mean_mm'], '.2f')} | {cell(h['drift_pct'], '.2f')} % | {cell(h['heading_rms_deg'], '.3f')} / {cell(m['heading_rms_deg'], '.3f')} |")
    w("")
    w(f"Heading RMS is the angle between estimated and true long axis after the first {STARTUP_S:g} s (AHRS")
    w("start-up ramp). The thesis does not report a heading error.")
    w("")
    w("## The three AHRS algorithms side by side")
    w("")
    w("Heading error RMS / max (°, after the first " + f"{STARTUP_S:g}" + " s) of the same runs, the same calibrations, each")
    w("algorithm at its default settings (`[ahrs]`, docs/config.md). Cost per sample: the floating-point")
    w("operations of one update, counted from the code (docs/method1.md, \"What each filter costs\").")
    w("")
    w("| scenario | " + " | ".join(ALGORITHM_NAMES[a] for a in ALGORITHMS) + " |")
    w("|---|" + "---|" * len(ALGORITHMS))
    for name, _, _, _, tr in results:
        w(f"| {name} | " + " | ".join(f"{cell(tr[a]['heading_rms_deg'], '.3f')} / {cell(tr[a]['heading_max_deg'], '.3f')}"
                                      for a in ALGORITHMS) + " |")
    w("| **operations per sample** | " + " | ".join(ops[a] for a in ALGORITHMS) + " |")
    w("")
    w("## Calibration (`wcefuse calibrate` on calib_rotation, the device of every scenario)")
    w("")
    w("```")
    w(cal_text.rstrip())
    w("```")
    w("")
    w("## Plots")
    w("")
    for name, kind, *_ in results:
        if kind != "calib":
            w(f"![{name}](results-method1/{name}.png)")
    w("")
    with open(os.path.join(REPO, "docs", "results-method1.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
