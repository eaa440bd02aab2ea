#!/usr/bin/env python3
"""Refuses a vector directory whose files do not match manifest.json (truncated or edited files).

check_manifest.py DIR [FIELD...]: on success prints the manifest's FIELDs on one line (default: vectors,
the cycle count; run.sh also asks for hex_words, the vectors.hex word count); exits 1 naming the first bad
file."""
import hashlib
import json
import sys
from pathlib import Path


def sha256_file(p: Path) -> str:
    h = hashlib.sha256()
    with p.open("rb") as f:
        while chunk := f.read(1 << 22):
            h.update(chunk)
    return h.hexdigest()


def main() -> int:
    d = Path(sys.argv[1])
    fields = sys.argv[2:] or ["vectors"]
    m = json.loads((d / "manifest.json").read_text())
    for name, want in m["files"].items():
        p = d / name
        if not p.exists():
            print(f"check_manifest: {p} missing", file=sys.stderr)
            return 1
        got = sha256_file(p)
        if got != want:
            print(f"check_manifest: {p} does not match manifest.json (sha256 {got}, manifest {want})",
                  file=sys.stderr)
            return 1
    print(" ".join(str(m[f]) for f in fields))
    return 0


if __name__ == "__main__":
    sys.exit(main())
