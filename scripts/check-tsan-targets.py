#!/usr/bin/env python3
"""Fails when a test the Makefile's TSan run selects (CONCURRENCY_TESTS) lives in an executable the
TSan build does not build (TSAN_TARGETS): such a test would silently drop out of the TSan run.

usage: check-tsan-targets.py MAKEFILE BUILD_DIR   (BUILD_DIR: a build with every test target)
"""
import re
import subprocess
import sys


def make_variable(text, name):
    match = re.search(r"^" + name + r"\s*:=\s*(.*)$", text, re.MULTILINE)
    if not match:
        sys.exit(f"{name} is not set in the Makefile")
    return match.group(1).strip()


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    makefile, build_dir = sys.argv[1], sys.argv[2]
    text = open(makefile, encoding="utf-8").read().replace("\\\n", " ")  # continued lines
    regex = make_variable(text, "CONCURRENCY_TESTS")
    targets = set(make_variable(text, "TSAN_TARGETS").split())
    listing = subprocess.run(["ctest", "-N", "-V", "-R", regex], cwd=build_dir, capture_output=True, text=True,
                             check=True).stdout
    tests = re.findall(r"^\s*Test\s+#\d+: (\S+)", listing, re.MULTILINE)
    commands = re.findall(r"Test command: (\S+)", listing)
    if not tests or len(tests) != len(commands):
        sys.exit(f"could not read ctest's listing of {regex!r} in {build_dir}")
    missing = sorted({f"{cmd.rsplit('/', 1)[-1]} ({test})" for test, cmd in zip(tests, commands)
                      if cmd.rsplit('/', 1)[-1] not in targets})
    if missing:
        sys.exit("TSAN_TARGETS misses executables of the TSan tests: " + ", ".join(missing))
    print(f"{len(tests)} TSan tests, all in the {len(targets)} TSAN_TARGETS")


if __name__ == "__main__":
    main()
