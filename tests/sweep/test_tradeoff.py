#!/usr/bin/python3
"""scripts/plot/tradeoff.py on the hand-made sweep of tests/sweep/data/tradeoff (three formats sets, one of them
missing the precision goals): the page names the cheapest qualifying set, states the gap to the silicon goals and
links both Pareto PNGs, which are written. Usage: test_tradeoff.py OUT_DIR (run from the repository root)."""
import pathlib
import subprocess
import sys

out = pathlib.Path(sys.argv[1])
out.mkdir(parents=True, exist_ok=True)
md = out / "tradeoff.md"
subprocess.run([sys.executable, "scripts/plot/tradeoff.py", "tests/sweep/data/tradeoff", "--out", str(md),
                "--title", "Hand-made sweep", "--command", "none"], check=True)
text = md.read_text()
checks = {
    "recommended": "**lean**: the least energy per sample among the 2 set(s) that qualify" in text,
    "gap": "area 60.0 kGE against 15.0 kGE (+45.0 kGE over)" in text,
    "tiny misses": "| tiny | 2 (2) | 0/2 |" in text,
    "pngs linked": "(tradeoff/error_vs_ge.png)" in text and "(tradeoff/error_vs_nj.png)" in text,
    "pngs written": all((out / "tradeoff" / f).stat().st_size > 0 for f in ("error_vs_ge.png", "error_vs_nj.png")),
}
failed = [k for k, ok in checks.items() if not ok]
if failed:
    print(text)
    sys.exit(f"test_tradeoff: failed: {', '.join(failed)}")
print("test_tradeoff: ok")
