#!/usr/bin/python3
"""Heading error budget of Method 1: heading RMS per simulator switch (docs/method1.md, "Where the heading error comes from").

Usage: /usr/bin/python3 scripts/heading_budget.py [--bin build/bin] [--out /tmp/wf-heading-budget]
       [--scenarios line_600mm,peristalsis_150mm,calib_rotation] [--algorithms hardware,kalman] [--arith float]

For each switch (a scenario override that zeroes one error mechanism of golden/testbed, or an [ahrs] override), every
scenario and the calib_rotation run of the same device (the scenario's `device_seed`: the bench's one device, unless
--seed N makes another draw of both) are simulated with the override, calibrated by `wcefuse calibrate`, localized with `wcefuse localize --method odometry-imu` and scored by
`wcefuse evaluate --frame lumen --heading-after 3`. Besides evaluate's heading RMS the script splits the long-axis
error into azimuth (mean and RMS, degrees about the vertical) and elevation, from the track and truth.csv.
Not run by the tests (about 10 s per switch and scenario).
"""
import argparse
import json
import math
import os
import re
import sys
import tomllib

import numpy as np

# The runner and CSV reader of the Method 1 results page: one way to run the tool and read its files.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot"))
from method1_results import read_csv, run  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STARTUP_S = 3.0

# name -> (scenario TOML appended to every scenario, [ahrs]/[calibration] config lines, what it zeroes)
SWITCHES = {
    "baseline": ("", "", "the scenarios as committed"),
    "no_gradient": ("[sensors.ambient]\ngradient_uT_per_m = 0.0\n", "", "(a) geomagnetic gradient 0"),
    "no_interference": ("[sensors.ambient]\ninterference_rms_uT = 0.0\n", "", "(a) interference 0"),
    "uniform_field": ("[sensors.ambient]\ngradient_uT_per_m = 0.0\ninterference_rms_uT = 0.0\n", "",
                      "(a) gradient and interference 0"),
    "no_mag_iron": ("[sensors.imu]\nmag_soft_iron_rms = 0.0\nmag_hard_iron_rms_uT = 0.0\n", "",
                    "(b) magnetometer soft and hard iron 0"),
    "no_mag_noise": ("[sensors.imu]\nmag_noise_rms_uT = 0.0\n", "", "magnetometer noise 0"),
    "no_accel_err": ("[sensors.imu]\naccel_scale_error_rms = 0.0\naccel_bias_rms_mg = 0.0\n", "",
                     "accelerometer scale and bias 0"),
    "no_gyro_err": ("[sensors.imu]\ngyro_bias_rms_dps = 0.0\ngyro_bias_walk_dps_rts = 0.0\ngyro_scale_error_rms = 0.0\n",
                    "", "(c) gyro bias, bias walk and scale error 0"),
    "gain_0.25": ("", "gain = 0.25\n", "(d) hardware AHRS gain 0.25 (default 0.5)"),
    "gain_0.1": ("", "gain = 0.1\n", "(d) hardware AHRS gain 0.1"),
    "gain_0.05": ("", "gain = 0.05\n", "(d) hardware AHRS gain 0.05"),
    "gain_0.02": ("", "gain = 0.02\n", "(d) hardware AHRS gain 0.02"),
}


def with_scenario_key(text, key, value):
    """The scenario text with `[scenario] key = value` (the key's line replaced, or added after the header)."""
    line = re.compile(rf"(?m)^{key} = .*$")
    if line.search(text):
        return line.sub(f"{key} = {value}", text, count=1)
    return text.replace("[scenario]\n", f"[scenario]\n{key} = {value}\n", 1)


def merged_scenario(src, extra, dst, device_seed=None):
    """The scenario file with the switch's tables merged in (a table the file has gets the keys added)."""
    text = open(src).read()
    if device_seed is not None:
        text = with_scenario_key(text, "device_seed", device_seed)
    for block in extra.strip().split("\n[") if extra.strip() else []:
        block = block if block.startswith("[") else "[" + block
        head, _, body = block.partition("\n")
        if head in text:
            text = text.replace(head + "\n", head + "\n" + body + "\n", 1)
        else:
            text += "\n" + head + "\n" + body + "\n"
    with open(dst, "w") as f:
        f.write(text)
    tomllib.loads(text)  # fail here, not in the simulator, on a bad merge
    return dst


def has_magnet(sc):
    """The capsule carries the Method 2 magnet (as scripts/plot/method1_results.py decides)."""
    capsule = sc.get("capsule", {})
    return bool(capsule.get("magnet", capsule.get("kind", "method2") != "method1"))


def split(truth, track):
    """(azimuth mean, azimuth RMS, elevation RMS) of the long-axis error after the start-up, degrees."""
    t = track["t_s"]
    keep = t >= STARTUP_S
    h_true = np.stack([np.interp(t, truth["t_s"], truth[c]) for c in ("hx", "hy", "hz")], axis=1)[keep]
    h_est = np.stack([track[c] for c in ("hx", "hy", "hz")], axis=1)[keep]
    az = np.degrees(np.angle(np.exp(1j * (np.arctan2(h_est[:, 1], h_est[:, 0]) - np.arctan2(h_true[:, 1], h_true[:, 0])))))
    horiz = np.hypot(h_true[:, 0], h_true[:, 1])
    az = az[horiz > 0.5]  # azimuth is defined only for a long axis away from the vertical
    el = np.degrees(np.arcsin(np.clip(h_est[:, 2], -1, 1)) - np.arcsin(np.clip(h_true[:, 2], -1, 1)))
    return float(np.mean(az)) if az.size else math.nan, float(np.sqrt(np.mean(az**2))) if az.size else math.nan, \
        float(np.sqrt(np.mean(el**2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--out", default="/tmp/wf-heading-budget")
    ap.add_argument("--scenarios", default="line_600mm,peristalsis_150mm,calib_rotation")
    ap.add_argument("--algorithms", default="hardware,kalman")
    ap.add_argument("--switches", default=",".join(SWITCHES))
    ap.add_argument("--arith", default="float")
    ap.add_argument("--seed", type=int, default=None,
                    help="run every scenario with this seed and this device seed (another capsule; default: as committed)")
    ap.add_argument("--config-extra", default="", help="lines added to the [ahrs] section of every run")
    a = ap.parse_args()
    exe = os.path.join(a.bin, "wcefuse")
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for sw in a.switches.split(","):
        if sw not in SWITCHES and sw.startswith("gain_"):  # any hardware AHRS gain: gain_0.03
            SWITCHES[sw] = ("", f"gain = {float(sw[5:])!r}\n", f"(d) hardware AHRS gain {sw[5:]}")
        scen_extra, ahrs_extra, what = SWITCHES[sw]
        cals = {}
        for name in a.scenarios.split(","):
            src = os.path.join(REPO, "golden", "scenarios", name + ".toml")
            with open(src, "rb") as f:
                sc = tomllib.load(f)
            seed = int(sc["scenario"].get("device_seed", sc["scenario"].get("seed", 1)))  # the device
            if a.seed is not None:  # another draw of the same scenario: its run and its devices
                seed = a.seed
                text = with_scenario_key(with_scenario_key(open(src).read(), "seed", seed), "device_seed", seed)
                src = os.path.join(a.out, f"{name}_seed{seed}.toml")
                os.makedirs(a.out, exist_ok=True)
                open(src, "w").write(text)
            d = os.path.join(a.out, sw)
            os.makedirs(d, exist_ok=True)
            if seed not in cals:
                cr = os.path.join(d, f"calib_device{seed}")
                cs = merged_scenario(os.path.join(REPO, "golden", "scenarios", "calib_rotation.toml"), scen_extra,
                                     os.path.join(d, f"calib_device{seed}.toml"), device_seed=seed)
                run([exe, "simulate", cs, "-o", cr, "--force", "-q"])
                cals[seed] = os.path.join(d, f"calibration_device{seed}.toml")
                run([exe, "calibrate", cr, "-o", cals[seed], "--belt-samples", "0"])
                if a.arith != "float":  # the chip calibrates the accelerometer by an offset only
                    txt = open(cals[seed]).read().splitlines()
                    txt = [l for l in txt if not l.startswith("imu_accel_s")]
                    open(cals[seed], "w").write("\n".join(txt) + "\n")
            rd = os.path.join(d, name)
            run([exe, "simulate", merged_scenario(src, scen_extra, os.path.join(d, name + ".toml")), "-o", rd, "--force", "-q"])
            truth = read_csv(os.path.join(rd, "truth.csv"))
            start = [truth[f"lumen_{c}_mm"][0] for c in "xyz"]
            decl = math.degrees(sc.get("sensors", {}).get("ambient", {}).get("declination_rad", 0.0))
            for algo in a.algorithms.split(","):
                if algo != "hardware" and ahrs_extra.startswith("gain"):
                    continue
                cfg = os.path.join(rd, f"cfg_{algo}.toml")
                with open(cfg, "w") as f:
                    f.write(f'[ahrs]\nalgorithm = "{algo}"\n{ahrs_extra}{a.config_extra}\n[odometry]\n')
                    f.write(f"start_position_mm = [{start[0]!r}, {start[1]!r}, {start[2]!r}]\nframe_yaw_deg = {decl!r}\n")
                    if has_magnet(sc):  # clipped magnetometer: yaw from the truth at the end of the start-up
                        h3 = [float(np.interp(STARTUP_S, truth["t_s"], truth[f"h{c}"])) for c in "xyz"]
                        f.write(f"start_heading = [{h3[0]!r}, {h3[1]!r}, {h3[2]!r}]\n")
                out = os.path.join(rd, f"track_{algo}_{a.arith}.csv")
                run([exe, "localize", rd, "--method", "odometry-imu", "--arith", a.arith, "--config", cfg,
                     "--calibration", cals[seed], "-o", out, "-q"])
                rep = out + ".report.json"
                run([exe, "evaluate", rd, out, "--frame", "lumen", "--heading-after", repr(STARTUP_S), "--report", rep])
                with open(rep) as f:
                    rms = json.load(f)["tracks"][0]["heading_error"]["rms_deg"]
                az_mean, az_rms, el_rms = split(truth, read_csv(out))
                rows.append((sw, name, algo, rms, az_mean, az_rms, el_rms))
                print(f"{sw:16s} {name:18s} {algo:9s} RMS {rms:.3f}  azimuth mean {az_mean:+.3f} RMS {az_rms:.3f}  "
                      f"elevation RMS {el_rms:.3f}", flush=True)
    with open(os.path.join(a.out, "budget.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
