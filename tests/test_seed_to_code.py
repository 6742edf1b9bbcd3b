#!/usr/bin/env python3
"""docs/seed-to-code.md against the lab manual (SEED.md) and the tree.

Checks that every "## N. Title" section of SEED.md has a row in the doc's table (first cell
"§N Title", the title as SEED.md spells it), that every file or folder the doc names in backticks
exists, that every case it names (`section/name`) is a file tests/cases/section/name.json, that each
row names at least one file and one case, and that `lockstep explain`'s table of section titles
(app/cmd_explain.cpp kSections) agrees with SEED.md.

SEED.md lives in ../shared beside the checkout, which a fresh clone lacks: it is looked for in the
parent of $LOCKSTEP_TESTDATA, then in SOURCE/../shared; when absent the test exits 77 (ctest SKIP).

usage: test_seed_to_code.py SOURCE_DIR
"""
import os
import re
import sys

SKIP = 77


def find_seed(src):
    candidates = []
    td = os.environ.get("LOCKSTEP_TESTDATA")
    if td:
        candidates.append(os.path.join(os.path.dirname(os.path.abspath(td.rstrip("/"))), "SEED.md"))
    candidates.append(os.path.join(src, "..", "shared", "SEED.md"))
    for c in candidates:
        if os.path.isfile(c):
            return os.path.normpath(c)
    return None, candidates


def seed_sections(text):
    return [(int(m.group(1)), m.group(2).strip()) for m in re.finditer(r"^## (\d+)\. (.+)$", text, re.M)]


FILE_EXT = re.compile(r"\.(cpp|h|hpp|md|glsl|vert|frag|json|py|sh|txt|script|yaml|yml)$")


def classify(token, case_sections):
    """'file', 'case' or None (a call, an enum, a command line ...)."""
    t = token.split("#", 1)[0]
    if " " in t or "(" in t or not t:
        return None, t
    if FILE_EXT.search(t) or t.endswith("/"):
        return "file", t
    m = re.fullmatch(r"([a-z]+)/([A-Za-z0-9_]+)", t)
    if m and m.group(1) in case_sections:
        return "case", t
    return None, t


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    src = os.path.abspath(sys.argv[1])
    found = find_seed(src)
    if isinstance(found, tuple):
        print("SKIP: SEED.md not found (looked in: %s); it lives in ../shared beside the checkout, "
              "or set LOCKSTEP_TESTDATA to ../shared/testdata" % ", ".join(os.path.normpath(c) for c in found[1]))
        return SKIP
    seed_path = found
    errors = []
    with open(seed_path, encoding="utf-8") as f:
        sections = seed_sections(f.read())
    if not sections:
        print("FAIL: %s has no '## N. Title' headings" % seed_path)
        return 1
    doc_path = os.path.join(src, "docs", "seed-to-code.md")
    if not os.path.isfile(doc_path):
        print("FAIL: %s is missing" % doc_path)
        return 1
    with open(doc_path, encoding="utf-8") as f:
        doc = f.read()
    case_sections = {d for d in os.listdir(os.path.join(src, "tests", "cases")) if os.path.isdir(os.path.join(src, "tests", "cases", d))}

    rows = {}
    for lineno, line in enumerate(doc.splitlines(), 1):
        m = re.match(r"^\|\s*§(\d+)\s+([^|]+?)\s*\|(.*)\|\s*$", line)
        if not m:
            continue
        rows.setdefault(int(m.group(1)), []).append((lineno, m.group(2).strip(), m.group(3)))

    for number, title in sections:
        if number not in rows:
            errors.append("SEED.md §%d '%s' has no row in docs/seed-to-code.md" % (number, title))
            continue
        for lineno, doc_title, rest in rows[number]:
            if doc_title != title:
                errors.append("docs/seed-to-code.md:%d: §%d is titled '%s', SEED.md says '%s'" % (lineno, number, doc_title, title))
    for number in rows:
        if number not in dict(sections):
            errors.append("docs/seed-to-code.md:%d: §%d is not a section of SEED.md" % (rows[number][0][0], number))

    files = cases = 0
    for number, entries in sorted(rows.items()):
        for lineno, _, rest in entries:
            row_files = row_cases = 0
            for token in re.findall(r"`([^`]+)`", rest):
                kind, path = classify(token, case_sections)
                if kind == "file":
                    row_files += 1
                    if not os.path.exists(os.path.join(src, path)):
                        errors.append("docs/seed-to-code.md:%d: §%d names %s, which does not exist" % (lineno, number, path))
                elif kind == "case":
                    row_cases += 1
                    if not os.path.isfile(os.path.join(src, "tests", "cases", path + ".json")):
                        errors.append("docs/seed-to-code.md:%d: §%d names case %s, but tests/cases/%s.json does not exist" % (lineno, number, path, path))
            if row_files == 0:
                errors.append("docs/seed-to-code.md:%d: §%d names no file" % (lineno, number))
            if row_cases == 0:
                errors.append("docs/seed-to-code.md:%d: §%d names no case" % (lineno, number))
            files += row_files
            cases += row_cases

    # lockstep explain prints these titles: they must be SEED.md's.
    explain = os.path.join(src, "app", "cmd_explain.cpp")
    if os.path.isfile(explain):
        with open(explain, encoding="utf-8") as f:
            table = dict((int(n), t) for n, t in re.findall(r'\{(\d+), "([^"]+)"\}', f.read()))
        for number, title in sections:
            if table.get(number) != title:
                errors.append("app/cmd_explain.cpp kSections: §%d is '%s', SEED.md says '%s'" % (number, table.get(number), title))

    for e in errors:
        print("FAIL: " + e)
    if errors:
        return 1
    print("ok: %d SEED.md sections (%s), each with a row; %d file and %d case references exist" % (len(sections), seed_path, files, cases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
