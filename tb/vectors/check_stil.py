#!/usr/bin/env python3
"""A small STIL 1.0 (IEEE 1450-1999) checker for the subset `wcefuse vectors` writes.

check_stil.py FILE [CYCLES]: parses the file into statements and blocks (strings '..' and "..",
annotations {* *}), then checks: the `STIL 1.0;` header; Signals (In/Out/InOut); SignalGroups whose
members are declared signals; a Timing WaveformTable with a Period and waveforms whose alternatives
(D/U, L/H/X) match their characters; a PatternBurst whose PatList names an existing Pattern; a
PatternExec naming the burst; a Pattern whose W names the table and whose V statements assign every
signal or group a value of its width with characters its waveform defines, inside Loop n blocks with
n >= 1 and inside MacroDefs macros called with `M name;` (parameterless: each macro's V statements are
checked where it is called, against the pattern's table). Prints the vector count (Loop multiplicities included) and, with CYCLES, requires it to match.
Not a full STIL parser: constructs outside this subset are rejected, not interpreted."""
import re
import sys

TOKEN = re.compile(r"\{\*.*?\*\}|'[^']*'|\"[^\"]*\"|[{};=]|[^\s{};=]+", re.S)


class StilError(Exception):
    pass


def parse(tokens, i=0, depth=0):
    """Returns (list of statements, next index); a statement is (words, block or None)."""
    out, words = [], []
    while i < len(tokens):
        t = tokens[i]
        if t.startswith("{*"):  # an annotation: `Ann {* text *}` is a whole statement
            if words == ["Ann"]:
                words = []
            i += 1
            continue
        if t == "{":
            block, i = parse(tokens, i + 1, depth + 1)
            out.append((words, block))
            words = []
            continue
        if t == "}":
            if words:
                raise StilError(f"statement {' '.join(words)} not ended by ';'")
            if depth == 0:
                raise StilError("unbalanced '}'")
            return out, i + 1
        if t == ";":
            out.append((words, None))
            words = []
        else:
            words.append(t)
        i += 1
    if depth:
        raise StilError("missing '}'")
    if words:
        raise StilError(f"trailing words {' '.join(words)}")
    return out, i


def blocks(stmts, name):
    return [(w, b) for w, b in stmts if w and w[0] == name and b is not None]


def one(stmts, name):
    found = blocks(stmts, name)
    if len(found) != 1:
        raise StilError(f"expected one {name} block, found {len(found)}")
    return found[0]


def check(text):
    stmts, _ = parse(TOKEN.findall(text))
    if not stmts or stmts[0] != (["STIL", "1.0"], None):
        raise StilError("the file must start with 'STIL 1.0;'")
    _, sig_block = one(stmts, "Signals")
    signals = {}
    for w, b in sig_block:
        if len(w) != 2 or w[1] not in ("In", "Out", "InOut") or b is not None:
            raise StilError(f"bad signal declaration {' '.join(w)}")
        signals[w[0]] = w[1]
    _, grp_block = one(stmts, "SignalGroups")
    width = {s: 1 for s in signals}
    for w, b in grp_block:
        if len(w) != 3 or w[1] != "=" or not (w[2].startswith("'") and w[2].endswith("'")):
            raise StilError(f"bad signal group {' '.join(w)}")
        members = [m.strip() for m in w[2].strip("'").split("+")]
        for m in members:
            if m not in signals:
                raise StilError(f"group {w[0]}: undeclared signal {m}")
        width[w[0]] = len(members)
    _, timing = one(stmts, "Timing")
    tables = {}
    for w, b in blocks(timing, "WaveformTable"):
        if len(w) != 2:
            raise StilError("WaveformTable needs a name")
        if not any(sw[:1] == ["Period"] for sw, _ in b):
            raise StilError(f"WaveformTable {w[1]} has no Period")
        _, wfs = one(b, "Waveforms")
        chars = {}
        for sw, sb in wfs:
            if len(sw) != 1 or sw[0] not in width or sb is None:
                raise StilError(f"waveform for unknown signal {' '.join(sw)}")
            for cw, events in sb:
                if len(cw) != 1 or events is None:
                    raise StilError(f"bad waveform {' '.join(cw)} of {sw[0]}")
                for ew, _ in events:
                    if len(ew) != 2 or not ew[0].startswith("'"):
                        raise StilError(f"bad event {' '.join(ew)} of {sw[0]}")
                    alts = ew[1].split("/")
                    if len(alts) != 1 and len(alts) != len(cw[0]):
                        raise StilError(f"{sw[0]}: {len(cw[0])} characters but {len(alts)} events")
                chars.setdefault(sw[0], set()).update(cw[0])
        tables[w[1]] = chars
    patterns = {w[1]: b for w, b in blocks(stmts, "Pattern") if len(w) == 2}
    bursts = {}
    for w, b in blocks(stmts, "PatternBurst"):
        _, pl = one(b, "PatList")
        for pw, _ in pl:
            if len(pw) != 1 or pw[0] not in patterns:
                raise StilError(f"PatList names unknown pattern {' '.join(pw)}")
        bursts[w[1]] = pl
    _, exe = one(stmts, "PatternExec")
    if not any(w[:1] == ["PatternBurst"] and len(w) == 2 and w[1] in bursts for w, _ in exe):
        raise StilError("PatternExec names no existing PatternBurst")
    macros = {}
    for w, b in blocks(stmts, "MacroDefs"):
        if len(w) > 2:
            raise StilError(f"bad MacroDefs {' '.join(w)}")
        for mw, mb in b:
            if len(mw) != 1 or mb is None:
                raise StilError(f"bad macro {' '.join(mw)}")
            macros[mw[0]] = mb
    total = 0
    for name, body in patterns.items():
        table = None

        def run(stmts_, mult, in_macro=()):
            nonlocal table, total
            for w, b in stmts_:
                if w[:1] == ["M"] and b is None:
                    if len(w) != 2 or w[1] not in macros:
                        raise StilError(f"pattern {name}: M names unknown macro {' '.join(w)}")
                    if w[1] in in_macro:
                        raise StilError(f"pattern {name}: macro {w[1]} calls itself")
                    run(macros[w[1]], mult, in_macro + (w[1],))
                    continue
                if w[:1] == ["W"] and b is None:
                    if len(w) != 2 or w[1] not in tables:
                        raise StilError(f"pattern {name}: W names unknown table")
                    table = tables[w[1]]
                elif w[:1] == ["Loop"] and b is not None:
                    if len(w) != 2 or not w[1].isdigit() or int(w[1]) < 1:
                        raise StilError(f"pattern {name}: bad Loop count {' '.join(w)}")
                    run(b, mult * int(w[1]), in_macro)
                elif w == ["V"] and b is not None:
                    if table is None:
                        raise StilError(f"pattern {name}: V before W")
                    for aw, ab in b:
                        if len(aw) != 3 or aw[1] != "=" or ab is not None or aw[0] not in width:
                            raise StilError(f"pattern {name}: bad assignment {' '.join(aw)}")
                        if len(aw[2]) != width[aw[0]]:
                            raise StilError(f"pattern {name}: {aw[0]} needs {width[aw[0]]} characters, not {aw[2]}")
                        bad = set(aw[2]) - table.get(aw[0], set())
                        if bad:
                            raise StilError(f"pattern {name}: {aw[0]} has no waveform for {''.join(sorted(bad))}")
                    total += mult
                else:
                    raise StilError(f"pattern {name}: unsupported statement {' '.join(w)}")

        run(body, 1)
    return total


def main() -> int:
    try:
        n = check(open(sys.argv[1]).read())
    except StilError as e:
        print(f"check_stil: {sys.argv[1]}: {e}", file=sys.stderr)
        return 1
    print(f"check_stil: {sys.argv[1]}: valid (subset of STIL 1.0), {n} vectors")
    if len(sys.argv) > 2 and n != int(sys.argv[2]):
        print(f"check_stil: {n} vectors, manifest says {sys.argv[2]}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
