#!/usr/bin/env python3
"""Sums a callgrind profile (valgrind --tool=callgrind, any events) by groups of functions.

Usage: scripts/callgrind-groups.py FILE NAME=REGEX [NAME=REGEX ...]

A group's cost is what runs inside its functions: their own cost plus the inclusive cost of every
call they make to functions outside the group (so the JIT code that llvmpipe's lp_rast_shade_*
call is counted with them, and a group function called by another is not counted twice). Each
group is one line: its name, then each event of the profile (Ir, D1mr, DLmr, ... as recorded).
Exit status 2 when the file cannot be read or is not a callgrind profile.
"""
import re
import sys


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    path = sys.argv[1]
    groups = [(n, re.compile(r)) for n, r in (a.split("=", 1) for a in sys.argv[2:])]
    try:
        lines = open(path, errors="replace").read().splitlines()
    except OSError as e:
        print(f"callgrind-groups.py: {path}: {e.strerror}", file=sys.stderr)
        sys.exit(2)
    events, npos = None, 1
    names = {}  # compressed name id -> name (fn= and cfn= share one table)
    group, callee_group, in_call = None, None, False  # the groups of the current function and callee
    totals = {n: None for n, _ in groups}

    def group_of(name):
        for n, r in groups:
            if r.search(name):
                return n
        return None

    def add(g, fields):
        vals = [int(v) if v.isdigit() else 0 for v in fields[npos:npos + len(events)]]
        vals += [0] * (len(events) - len(vals))
        t = totals[g]
        totals[g] = vals if t is None else [a + b for a, b in zip(t, vals)]

    def name(rest):
        m = re.match(r"\((\d+)\)(?: (.*))?$", rest)
        if not m:
            return rest
        if m.group(2):
            names[m.group(1)] = m.group(2)
        return names.get(m.group(1), "")

    for no, line in enumerate(lines, 1):
        if line.startswith("events:"):
            events = line.split()[1:]
        elif line.startswith("positions:"):
            npos = len(line.split()) - 1
        elif line.startswith("fn="):
            group = group_of(name(line[3:]))
        elif line.startswith("cfn="):
            callee_group = group_of(name(line[4:]))
        elif line.startswith("calls="):
            in_call = True
        elif line and (line[0].isdigit() or line[0] in "+-*"):
            if events is None:
                print(f"callgrind-groups.py: {path}:{no}: a cost line before the 'events:' line", file=sys.stderr)
                sys.exit(2)
            if in_call:
                in_call = False
                if group is not None and callee_group != group:
                    add(group, line.split())
            elif group is not None:
                add(group, line.split())
    if events is None:
        print(f"callgrind-groups.py: {path}: not a callgrind profile (no 'events:' line)", file=sys.stderr)
        sys.exit(2)
    print("group " + " ".join(events))
    for n, _ in groups:
        print(n + " " + " ".join(str(v) for v in (totals[n] or [0] * len(events))))


if __name__ == "__main__":
    main()
