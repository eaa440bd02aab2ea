#!/usr/bin/env python3
"""Collects the sign-off results in OUT_DIR (area.json, sta_*.log, equivalence.log, power_*.log written
by scripts/syn/signoff.sh) into OUT_DIR/signoff.json and the report OUT_DIR/silicon.md (docs/silicon.md).
"""
import argparse
import hashlib
import json
import re
import shutil
import tomllib
from pathlib import Path

from netlist_area import liberty_cells


def slacks(log):
    """{block: worst setup slack ns} from a sta_timing.tcl log."""
    return {m.group(1): float(m.group(2)) for m in re.finditer(r"^wf_slack (\S+) (\S+)$", log, re.M)
            if m.group(2) != "none"}


def critical_path(log):
    """The text of the critical path report (the clk group) from a sta_timing.tcl log."""
    i = log.find("Path Group: clk")
    if i < 0:
        return ""
    start = log.rfind("Startpoint:", 0, i)
    end = log.find("slack", i)
    return log[start: log.find("\n", end) + 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", required=True)
    ap.add_argument("--settings", required=True)
    ap.add_argument("--top", default="wf_top", help="the mapped top (its netlist is OUT_DIR/TOP.v)")
    ap.add_argument("--quick", action="store_true", help="one block: area and timing only")
    ap.add_argument("--clock-mhz", type=float)
    ap.add_argument("--cycles-per-sample", type=int)
    ap.add_argument("--scenarios", nargs="*", default=[])
    ap.add_argument("--equivalence")
    ap.add_argument("--elapsed", type=int, default=0, help="wall time of the flow (s)")
    ap.add_argument("--reused", nargs="*", default=[], help="steps not re-run in this invocation")
    ap.add_argument("--docs", help="also copy the report here")
    ap.add_argument("--formats-pkg", default="rtl/wf_formats_pkg.sv",
                    help="the formats package the flow read (its SHA-256 names the formats set in signoff.json)")
    args = ap.parse_args()
    out = Path(args.out)
    cfg = tomllib.load(open(args.settings, "rb"))
    area = json.load(open(out / "area.json"))
    check_mhz = cfg["clock"]["check_mhz"]
    check_ns = 1e3 / check_mhz
    check_log = (out / "sta_check.log").read_text()
    s_check = slacks(check_log)
    fmax = {b: 1e3 / (check_ns - s) for b, s in s_check.items()}
    total = area["total"]
    res = {
        "netlist": f"{args.top}.v",
        "area_um2": round(total["area_um2"], 1),
        "ge": round(total["ge"], 1),
        "cells": total["cells"],
        "flops": total["flops"],
        "fmax_mhz": round(fmax["total"], 3),
        "check_clock_mhz": check_mhz,
        "slack_ns_at_check_clock": round(s_check["total"], 3),
        "formats_pkg_sha256": hashlib.sha256(Path(args.formats_pkg).read_bytes()).hexdigest(),
    }
    if args.quick:
        json.dump(res, open(out / "signoff.json", "w"), indent=1)
        print(f"signoff_report: {res['cells']} cells, {res['ge']:.0f} GE, {res['flops']} flops, "
              f"fmax {res['fmax_mhz']:.1f} MHz")
        return
    s_need = slacks((out / "sta_needed.log").read_text())
    eq = (out / "equivalence.log").read_text()
    mism = int(re.search(r"^mismatches (\d+)", eq, re.M).group(1))
    recs = int(re.search(r"^records (\d+)", eq, re.M).group(1))
    sample_hz = cfg["clock"]["sample_hz"]
    per_scen = {}
    for s in args.scenarios:
        if not (out / f"power_{s}.json").exists():
            continue   # the flow stopped before this scenario's power (reported as not measured)
        p = json.load(open(out / f"power_{s}.json"))
        act_head = (out / "runs" / f"{s}.activity").read_text().split("\n", 1)[0]
        per_scen[s] = {
            "internal_uw": p["internal_w"] * 1e6, "switching_uw": p["switching_w"] * 1e6,
            "leakage_uw": p["leakage_w"] * 1e6, "total_uw": p["total_w"] * 1e6,
            "energy_nj_per_sample": p["total_w"] / sample_hz * 1e9,
            "dynamic_nj_per_sample": (p["internal_w"] + p["switching_w"]) / sample_hz * 1e9,
            "activity_window": act_head.lstrip("# "),
            "instances_without_activity": p["instances_without_activity"],
            "blocks_uw": {b: v * 1e6 for b, v in p["blocks_w"].items()},
        }
    first = per_scen[next(iter(per_scen))] if per_scen else None
    res.update({
        "clock_mhz": args.clock_mhz,
        "cycles_per_sample": args.cycles_per_sample,
        "sample_hz": sample_hz,
        "slack_ns_at_clock": round(s_need["total"], 3),
        "power_uw": round(first["total_uw"], 4) if first else None,
        "energy_nj_per_sample": round(first["energy_nj_per_sample"], 4) if first else None,
        "power_scenario": next(iter(per_scen)) if per_scen else None,
        "gate_level_mismatches": mism,
        "gate_level_records": recs,
        "gate_level_trace": args.equivalence,
        "scenarios": per_scen,
        "blocks": {b: {"cells": a["cells"], "area_um2": round(a["area_um2"], 1), "ge": round(a["ge"], 1),
                       "flops": a["flops"], "fmax_mhz": round(fmax[b], 3) if b in fmax else None}
                   for b, a in area["blocks"].items()},
        "flow_seconds": args.elapsed,
        "flow_steps_reused": args.reused,
        "flops_by_type": {c: sum(a["by_type"].get(c, 0) for a in area["blocks"].values())
                          for c in ("DFFSR", "DFFPOSX1", "DFFNEGX1")},
        "cell_area_um2": {c: a for c, (a, _) in liberty_cells(cfg["library"]["liberty"]).items()},
        "ge_area_um2": area["ge_area_um2"],
    })
    json.dump(res, open(out / "signoff.json", "w"), indent=1)
    (out / "silicon.md").write_text(markdown(res, cfg, critical_path(check_log)))
    if args.docs:
        shutil.copy(out / "silicon.md", args.docs)
    print(f"signoff_report: {res['ge']:.0f} GE, fmax {res['fmax_mhz']:.1f} MHz, "
          f"{res['power_uw']} uW, {res['energy_nj_per_sample']} nJ/sample, {mism} mismatches")


def markdown(r, cfg, crit):
    """docs/silicon.md from the sign-off results."""
    th, goals = cfg["thesis"], cfg["goals"]
    scen = r["scenarios"]
    names = list(scen)
    order = sorted(r["blocks"], key=lambda b: -r["blocks"][b]["ge"])
    # Per block: what was done to cut it (docs/rtl.md, "Flops without reset"), then what is left.
    cut = {
        "ahrs": "done: the operand file, accumulator, gain and rejection counters without reset; operand "
                "entries 32 bits (were 34: every value is a format of at most 32 bits); names never live together share "
                "an entry (22 entries, were 32). Left: narrower state formats; fewer operand-mux inputs",
        "fusion": "done: position, prediction, direction and alpha without reset. Left: narrower position "
                  "and moment formats; sharing the normalizer with the AHRS",
        "registers": "done: the registered write address and data without reset (one clamp shared by all "
                     "settings mapped larger, 16.6 against 13.4 kGE: one clamp per setting, each against constants). "
                     "Left: the settings keep their reset (read back over the bus); stored widths of the "
                     "clamped range (CamMask 4, HeadingAxis 2 bits ...), narrower formats buy little (docs/tradeoff.md)",
        "mul": "left: an iterative radix-4 multiplier (17 cycles per product) instead of the MulW x MulW array "
               "would fit the needed clock but raise the cycles per sample (and lower the co-simulation "
               "rate) by an order of magnitude; not done",
        "calib": "done: the calibrated accelerometer and gyroscope are combinational (no latched copies), "
                 "accumulator and magnetometer without reset. Left: narrower calibration scales",
        "glue": "done: the latched input record without reset. Left: reading the input ports while the sample "
                "runs instead (needs wf_chip to hold its record until out_valid: docs/rtl.md, \"Input record "
                "contract\")",
        "heading": "done: accumulator and heading without reset. Left: narrower heading format",
        "flow_accum": "done: mean, D_mx and distance without reset. Left: narrower accumulators",
    }
    L = []
    L.append("# Silicon: gate-level sign-off on OSU 0.18 µm\n")
    L.append("Generated by `scripts/syn/signoff.sh` (settings `scripts/syn/signoff.toml`) from the mapped netlist "
             "of `wf_top`; do not edit by hand. Tools: Yosys 0.23 (`synth`, `dfflibmap -liberty`, `abc -liberty`), "
             "OpenSTA (typical corner, the liberty's only one), Verilator on the netlist with zero-delay cell "
             "models generated from the liberty (`scripts/syn/liberty_models.py`), built with `-fno-dfg` "
             "(Verilator 5.006's data-flow-graph optimizer miscomputed the netlist: every field wrong, while "
             "Icarus on the same netlist agreed with the model) and `-fno-const-bit-op-tree` (its bit-operation "
             "tree rewrite miscomputed the netlists of narrower formats sets the same way) and with internal buses split into "
             "single-bit nets (`scripts/syn/simnet.ys.in`). "
             "Library: Debian "
             "`qflow-tech-osu018` (`osu018_stdcells.lib`); 1 GE = one NAND2X1 "
             f"({cfg['library']['ge_cell']}, 24 µm²).\n")
    L.append("## Whole chip\n")
    L.append("| figure | value | goal |\n|---|---|---|")
    L.append(f"| cells | {r['cells']} | |")
    L.append(f"| area | {r['area_um2']:.0f} µm² = {r['ge'] / 1e3:.1f} kGE | ≤ {goals['max_kge']:.0f} kGE "
             f"(gap × {r['ge'] / 1e3 / goals['max_kge']:.1f}) |")
    L.append(f"| flip-flops | {r['flops']} | |")
    L.append(f"| fmax (critical path, typical) | {r['fmax_mhz']:.1f} MHz | |")
    L.append(f"| cycles per sample | {r['cycles_per_sample']} | |")
    L.append(f"| needed clock ({r['cycles_per_sample']} × {r['sample_hz']:.0f} Hz) | {r['clock_mhz'] * 1e3:.3f} kHz, "
             f"slack {r['slack_ns_at_clock'] / 1e3:.1f} µs | |")
    L.append(f"| slack at {r['check_clock_mhz']:.0f} MHz | {r['slack_ns_at_check_clock']:.1f} ns | |")
    for s in names:
        p = scen[s]
        L.append(f"| power at the needed clock, {s} | {p['total_uw']:.3f} µW (internal {p['internal_uw']:.3f}, "
                 f"switching {p['switching_uw']:.3f}, leakage {p['leakage_uw']:.3f}) | |")
        L.append(f"| energy per sample, {s} | {p['energy_nj_per_sample']:.1f} nJ (dynamic part "
                 f"{p['dynamic_nj_per_sample']:.2f} nJ) | ≤ {goals['max_nj_per_sample']:.0f} nJ (gap × "
                 f"{p['energy_nj_per_sample'] / goals['max_nj_per_sample']:.1f}) |")
    L.append(f"| gate-level mismatches ({r['gate_level_trace']}, {r['gate_level_records']} records) | "
             f"{r['gate_level_mismatches']} | 0 |")
    reused = f" (not re-run, outputs were up to date: {', '.join(r['flow_steps_reused'])})" \
        if r["flow_steps_reused"] else ""
    L.append(f"| flow wall time of this run | {r['flow_seconds']} s{reused} | ≤ 600 s |\n")
    L.append(f"The needed clock is the most cycles per sample seen on the equivalence trace "
             f"({r['gate_level_trace']}); other inputs take more (docs/rtl.md, the datapath's worst case), "
             "and the clock-driven part of the power (the flops' clock pins, most of the internal power) "
             "grows in proportion to the clock. Activity windows: "
             + "; ".join(f"{s} {scen[s]['activity_window']}" for s in names) + ".\n")
    if not names:
        L.append("Power and energy were not measured in this run (the flow stopped before the activity "
                 "simulations).\n")
        L.append("## Critical path (typical corner)\n")
        L.append("```\n" + crit.strip() + "\n```\n")
        return "\n".join(L)
    p0 = scen[names[0]]
    mcu_nj = th["microcontroller_mw"] * 1e-3 / r["sample_hz"] * 1e9
    radio_nj = th["radio_mw"] * 1e-3 / r["sample_hz"] * 1e9
    L.append("## Next to the thesis's capsule (Table 4.2)\n")
    L.append("| | power | energy per sample at "
             f"{r['sample_hz']:.0f} Hz |\n|---|---|---|")
    L.append(f"| microcontroller | {th['microcontroller_mw']} mW | {mcu_nj / 1e3:.1f} µJ |")
    L.append(f"| radio | {th['radio_mw']} mW | {radio_nj / 1e3:.1f} µJ |")
    for s in names:
        p = scen[s]
        L.append(f"| this chip, {s} | {p['total_uw']:.2f} µW | {p['energy_nj_per_sample']:.1f} nJ "
                 f"({mcu_nj / p['energy_nj_per_sample']:.0f} × below the microcontroller) |")
    L.append("")
    L.append("The chip does the microcontroller's work (the localization datapath), so its figure is the one "
             "to set against the microcontroller's. It does not replace the radio: what would cut the "
             "radio's share is sending less per sample (the pose the chip computes instead of the raw "
             "sensor record), which this report does not measure.\n")
    L.append("## Per block\n")
    hdr = "| block | cells | GE | flops | fmax MHz | " + " | ".join(f"µW {s}" for s in names) + \
          " | " + " | ".join(f"nJ/sample {s}" for s in names) + " | what would cut it |"
    L.append(hdr)
    L.append("|" + "---|" * (6 + 2 * len(names)))
    for b in order:
        a = r["blocks"][b]
        fm = f"{a['fmax_mhz']:.1f}" if a["fmax_mhz"] else "–"
        pw = " | ".join(f"{scen[s]['blocks_uw'].get(b, 0.0):.3f}" for s in names)
        en = " | ".join(f"{scen[s]['blocks_uw'].get(b, 0.0) / r['sample_hz'] * 1e3:.1f}" for s in names)
        L.append(f"| {b} | {a['cells']} | {a['ge']:.0f} | {a['flops']} | {fm} | {pw} | {en} | {cut.get(b, '')} |")
    L.append(f"| **total** | {r['cells']} | {r['ge']:.0f} | {r['flops']} | {r['fmax_mhz']:.1f} | " +
             " | ".join(f"{scen[s]['total_uw']:.3f}" for s in names) + " | " +
             " | ".join(f"{scen[s]['energy_nj_per_sample']:.1f}" for s in names) + " | |\n")
    flop_ge = {c: r["cell_area_um2"][c] / r["ge_area_um2"] for c in ("DFFSR", "DFFPOSX1")}
    n_sr = r["flops_by_type"].get("DFFSR", 0)
    n_plain = r["flops_by_type"].get("DFFPOSX1", 0)
    flops_kge = (n_sr * flop_ge["DFFSR"] + n_plain * flop_ge["DFFPOSX1"]) / 1e3
    L.append(f"Flip-flops: {n_sr} DFFSR (asynchronous reset, {flop_ge['DFFSR']:.1f} GE each) for the flops whose "
             f"reset value can be observed, {n_plain} DFFPOSX1 (no reset, {flop_ge['DFFPOSX1']:.1f} GE) for "
             f"those written before they are read or set by the state reset (docs/rtl.md, \"Flops without "
             f"reset\"); together {flops_kge:.1f} kGE of the {r['ge'] / 1e3:.1f} kGE (before their enable "
             f"multiplexers).\n")
    L.append("Blocks are the instances of `wf_top` (`u_calib`, `u_ahrs`, ...); `registers` is the register "
             "block `u_regs` (rtl/wf_regs.sv: the settings registers, the registered bus write, the bus "
             "decode and read multiplexer), `glue` is `wf_top`'s own logic (sequencer, operand multiplexer, "
             "the latched input record, status). A block's fmax is that of the worst path ending in its "
             "flops.\n")
    L.append("## How the figures are made\n")
    L.append("- **Area**: the liberty's cell areas summed over the flattened netlist; GE = area / NAND2X1.")
    L.append("- **Timing**: ideal clock, inputs and outputs at zero external delay, no wire-load model (the "
             "liberty has none): wires add only the pins' capacitance. fmax = 1 / (check period − slack).")
    L.append(f"- **Activity**: the golden scenarios are simulated (`wcefuse simulate`, `wcefuse trace`), the "
             f"netlist runs the trace in the vector bench `tb/gate/wf_top_vectors_tb.sv` (every record compared "
             f"with the model there too), and records "
             f"{cfg['activity']['window_from']} .. {cfg['activity']['window_from'] + cfg['activity']['window_records'] - 1} "
             "are dumped; every net bit's toggles per clock cycle are counted (`scripts/syn/vcd_activity.py`).")
    L.append("- **Power**: the 2019 OpenSTA of Debian cannot take per-net activities (`set_power_activity -pins` "
             "calls a missing procedure, and its activity propagation overwrites every pin from the primary "
             "inputs), so OpenSTA reports each instance's power at the needed clock twice, at 0 and at 1 "
             "toggle per cycle on every output (`scripts/syn/sta_power.tcl`), and each instance's power is "
             "idle + a × (unit − idle) with a its output net's measured toggles per cycle "
             "(`scripts/syn/power_from_activity.py`; internal and switching power are linear in the toggle "
             "rate; a full or half adder takes the mean of its two outputs; internal power of input pins is "
             "scaled with the output's rate). Energy per sample = power / sample rate (the chip clocked "
             "continuously at the needed clock).")
    L.append("- **Not modelled**: the clock tree (ideal clock; the flops' clock-pin internal power is counted), "
             "I/O pads, SRAM (there is none: all state is flops), wires beyond pin capacitance (no wire-load "
             "model, no placement), glitches (zero-delay simulation counts only functional toggles), the "
             "bench's two handshake cycles per record are in the activity window (the chip would idle "
             "there), and process/voltage/temperature corners other than typical.")
    L.append(f"- **Equivalence**: every output field of every record of {r['gate_level_trace']} compared with "
             "the fixed-point model's expected values from the trace, at gate level.\n")
    L.append("## Where the energy goes and what would cut it\n")
    leak_share = p0["leakage_uw"] / p0["total_uw"]
    L.append(f"At the needed clock the chip idles almost all the time: leakage is {leak_share * 100:.0f} % of the "
             f"power on {names[0]}, so energy per sample is set by area × time, not by switching. "
             f"The switching part alone is {p0['dynamic_nj_per_sample']:.2f} nJ per sample. What would cut it: "
             "power gating (or a retention sleep) between samples, which removes the leakage for the "
             "(1 − busy) fraction of each 20 ms sample period; less area (the per-block column above: "
             "iterative multiplier, narrower settings registers and formats, no latched input record); "
             "clock gating of idle blocks, which removes the flops' clock power in the blocks that are not "
             "running. The trade-off study sweeps these.\n")
    L.append("## Running the sign-off\n")
    L.append("- Whole flow: `bash scripts/syn/signoff.sh OUT_DIR` (needs `build/bin/wcefuse`, or `WCEFUSE=path`) "
             "writes OUT_DIR/wf_top.v (the netlist OpenSTA reads), OUT_DIR/wf_top_sim.v (the same netlist with "
             "single-bit nets, simulated), OUT_DIR/signoff.json and OUT_DIR/silicon.md; `WF_SIGNOFF_DOCS=1` "
             "also writes this page. A step whose outputs are newer than its inputs is not re-run "
             "(`WF_SIGNOFF_FRESH=1` forces every step).")
    L.append("- Another formats set (a point of the trade-off study, docs/sweep.md): "
             "`WF_FORMATS_PKG=BUILD/generated/rtl/wf_formats_pkg.sv WCEFUSE=BUILD/bin/wcefuse bash "
             "scripts/syn/signoff.sh OUT_DIR`, BUILD being a build of that set; the blocks' parameter defaults "
             "come from the package too, so a single block (`signoff.sh OUT_DIR wf_flow_accum`) follows it. "
             "`signoff.json` records the package's SHA-256 (`formats_pkg_sha256`).")
    L.append("- Netlist against the model only: `ctest --test-dir build -L signoff` (`test_gate_level`: maps, "
             "builds the netlist with Verilator, replays golden/traces/line_150mm.csv, 0 mismatches "
             "required). Not run by `scripts/test.sh`: the Verilator build of the netlist takes about "
             "7 CPU-minutes.")
    L.append("- In CI: `scripts/checks/35-signoff-quick.sh` maps and times one block (`wf_heading`).\n")
    L.append("## Critical path (typical corner)\n")
    L.append("```\n" + crit.strip() + "\n```\n")
    return "\n".join(L)


if __name__ == "__main__":
    main()
