#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Fails when doc/rsr.1 misses a subcommand or an option that `rsr` offers.

    check-man.py RSR MAN_PAGE

Reads `rsr --help` for the subcommands and `rsr COMMAND --help` for their
options; each must appear in the man page (as roff writes it, \\-\\-name).
Also asks man(1), when installed, to format the page without warnings.
"""
import re
import shutil
import subprocess
import sys


def help_text(rsr, *args):
    r = subprocess.run([rsr, *args, "--help"], capture_output=True, text=True, timeout=60)
    return r.stdout


def main(rsr, man):
    with open(man) as f:
        page = f.read().replace("\\-", "-")
    problems = []
    commands = re.findall(r"^  (\w+) {2,}", help_text(rsr), re.M)
    if not commands:
        problems.append("rsr --help lists no commands")
    for cmd in commands:
        if not re.search(r"^\.SS rsr %s\b" % cmd, page, re.M):
            problems.append("rsr.1 has no section for 'rsr %s'" % cmd)
        for option in sorted(set(re.findall(r"(--[a-z0-9][a-z0-9-]*)", help_text(rsr, cmd)))):
            if option != "--help" and not re.search(re.escape(option) + r"\b", page):
                problems.append("rsr.1 does not mention 'rsr %s %s'" % (cmd, option))
    if shutil.which("man"):
        r = subprocess.run(["man", "--warnings", "-E", "UTF-8", "-l", "-Tutf8", man],
                           capture_output=True, text=True,
                           env={"MANWIDTH": "80", "PATH": "/usr/bin:/bin"})
        if r.returncode != 0 or r.stderr.strip():
            problems.append("man reports: " + r.stderr.strip())
    for p in problems:
        print("FAIL", p)
    print("%d commands, %d problems" % (len(commands), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
