#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Fails when a public function of rsr.h lacks its documentation.

    check-documented.py RSR_H REFERENCE_MD [DOXYGEN DOXYFILE WARNINGS_FILE]

Every function declared in the header needs a doc comment (/** ... */ right
before it) with an @since tag, and a row in the ownership/threads/errors
table of REFERENCE_MD. With DOXYGEN, doxygen also runs over the header and
any warning about a function (undocumented, bad @p names) fails the test;
warnings about other members are printed as notes.
"""
import os
import re
import subprocess
import sys

DECL = re.compile(r"^[A-Za-z_][\w \t\*]*?\b(rsr_\w+)\s*\(", re.M)


def declarations(text):
    """(name, doc comment before it or None) for each function declaration."""
    out = []
    for m in DECL.finditer(text):
        before = text[:m.start()].rstrip()
        doc = None
        if before.endswith("*/"):
            start = before.rfind("/*")
            if before[start:start + 3] == "/**":
                doc = before[start:]
        out.append((m.group(1), doc))
    return out


def strip_comments_keep_lines(text):
    """The header with comment bodies blanked, so commented names are ignored."""
    return re.sub(r"/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)


def check_header(header, reference):
    with open(header) as f:
        text = f.read()
    code = strip_comments_keep_lines(text)
    names = [m.group(1) for m in DECL.finditer(code)]
    docs = dict(declarations(text))
    with open(reference) as f:
        rows = set(re.findall(r"^\|\s*(rsr_\w+)\s*\|", f.read(), re.M))
    problems = []
    for name in names:
        doc = docs.get(name)
        if doc is None:
            problems.append("%s: %s has no /** doc comment */" % (header, name))
        elif "@since" not in doc:
            problems.append("%s: %s's doc comment has no @since" % (header, name))
        if name not in rows:
            problems.append("%s: %s has no row in the ownership/threads/errors table"
                            % (reference, name))
    for name in sorted(rows - set(names)):
        problems.append("%s: row for %s, which rsr.h does not declare" % (reference, name))
    return names, problems


def check_doxygen(doxygen, doxyfile, warnings_file):
    # doxygen opens its warning log before it creates the output folder.
    os.makedirs(os.path.dirname(warnings_file), exist_ok=True)
    r = subprocess.run([doxygen, doxyfile], capture_output=True, text=True)
    if r.returncode != 0:
        return ["doxygen failed: " + r.stderr.strip()]
    with open(warnings_file) as f:
        warnings = [w for w in f.read().splitlines() if "warning:" in w]
    problems = []
    for w in warnings:
        if "(function)" in w or "@param" in w or "argument" in w:
            problems.append(w)
        else:
            print("note:", w)
    return problems


def self_test():
    """The checker itself must catch a missing comment and a missing @since."""
    sample = ("/** Documented. @since 0.1 */\nint rsr_a(void);\n"
              "/* Not a doc comment. */\nint rsr_b(void);\n"
              "/** No since. */\nvoid rsr_c(int x);\n"
              "/** A comment naming rsr_d(), then a declaration. @since 0.1 */\n"
              "rsr_status rsr_e(const rsr_map *map, int32_t x,\n               int32_t y);\n")
    names = [m.group(1) for m in DECL.finditer(strip_comments_keep_lines(sample))]
    docs = dict(declarations(sample))
    assert names == ["rsr_a", "rsr_b", "rsr_c", "rsr_e"], names
    assert docs["rsr_b"] is None and "@since" not in docs["rsr_c"] and docs["rsr_e"], docs


def main(argv):
    self_test()
    names, problems = check_header(argv[1], argv[2])
    if len(argv) > 5 and argv[3]:
        problems += check_doxygen(argv[3], argv[4], argv[5])
    for p in problems:
        print("FAIL", p)
    print("%d functions, %d problems" % (len(names), len(problems)))
    return 1 if problems or not names else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
