"""The skipped and xfailed tests of the pytest runs of one ctest run, from their JUnit files.

    python3 tests/pytest_summary.py <build>/pytest [--since <epoch seconds>]

ctest --output-on-failure prints nothing of a test that passes, so a pytest test that skips or
xfails inside a passing ctest test would go unseen. Every pytest run of tests/CMakeLists.txt writes
<build>/pytest/<ctest name>.xml; scripts/test.sh calls this after ctest with the time it started,
so only the files of this run count. Prints one line per skipped or xfailed test with its reason,
and a count line ("pytest: 2 skipped, 1 xfailed in 26 files of this run"), also when there are
none. The exit status is 0: a skip is reported, not failed (a strict xfail that passes fails its
ctest test already).
"""
from __future__ import annotations

import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def outcomes(path: Path) -> list[tuple[str, str, str]]:
    """(kind, test id, reason) of the skipped and xfailed tests of one JUnit file; kind is
    "skipped" or "xfailed" (pytest writes both as <skipped>, an xfail with type pytest.xfail)."""
    found = []
    for case in ET.parse(path).getroot().iter("testcase"):
        for skipped in case.findall("skipped"):
            kind = "xfailed" if skipped.get("type") == "pytest.xfail" else "skipped"
            reason = (skipped.get("message") or skipped.text or "").strip().replace("\n", " ")
            found.append((kind, f"{case.get('classname')}::{case.get('name')}", reason))
    return found


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=Path, help="folder of the JUnit files (<build>/pytest)")
    parser.add_argument("--since", type=float, default=0.0,
                        help="only files written at or after this time (seconds since the epoch)")
    args = parser.parse_args(argv)
    files = sorted(p for p in args.results.glob("*.xml") if p.stat().st_mtime >= args.since)
    counts = {"skipped": 0, "xfailed": 0}
    for path in files:
        try:
            found = outcomes(path)
        except ET.ParseError as error:
            print(f"pytest: {path.stem}: unreadable JUnit file ({error})")
            continue
        for kind, test, reason in found:
            counts[kind] += 1
            print(f"pytest: {kind.upper()} {path.stem}: {test}: {reason}")
    print(f"pytest: {counts['skipped']} skipped, {counts['xfailed']} xfailed in {len(files)} "
          f"pytest run(s) of this ctest run")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
