#!/usr/bin/env python3
"""Fails when ctest skipped a test that is not allowed to skip.

    tools/check_skips.py JUNIT [ALLOWLIST]

JUNIT is ctest's report (`ctest --output-junit FILE`), ALLOWLIST defaults to
.ci/allowed_skips.txt. The tests skip (GTEST_SKIP) where a tool they need is missing;
tools/bootstrap.sh installs every one, so in CI a skip means something broke. A skipped test
passes this check only when an allow-list line matches both its name and its skip message.

Allow-list lines: `NAME GLOB | TEXT THE SKIP MESSAGE CONTAINS | WHY CI MAY SKIP IT`; `#` starts a
comment line. The message is gtest's (the text after "Skipped"), so a test allowed to skip for
one reason still fails this check when it skips for another.

A test counts as skipped when ctest says so (gtest_discover_tests sets SKIP_REGULAR_EXPRESSION,
ctest reports status "notrun" with <skipped/>), when it was disabled, or when its output has
gtest's "[  SKIPPED ]" line anyway (an older CMake without that regex calls it passed).
"""
import fnmatch
import re
import sys
import xml.etree.ElementTree as ET


def load_allowlist(path):
    entries = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = [x.strip() for x in line.split(" | ")]
            if len(fields) != 3 or not all(fields):
                sys.exit(f"{path}:{number}: want 'NAME GLOB | MESSAGE TEXT | REASON', got: {line}")
            entries.append({"glob": fields[0], "text": fields[1], "why": fields[2], "where": f"{path}:{number}",
                            "used": 0})
    return entries


def skip_message(out):
    m = re.search(r": Skipped\n(.*?)\n\[  SKIPPED \]", out, re.S)
    return m.group(1).strip() if m else ""


def main(argv):
    if len(argv) not in (2, 3):
        sys.exit(__doc__)
    junit = argv[1]
    allow = load_allowlist(argv[2] if len(argv) == 3 else ".ci/allowed_skips.txt")
    try:
        cases = list(ET.parse(junit).getroot().iter("testcase"))
    except (OSError, ET.ParseError) as e:
        sys.exit(f"check_skips: cannot read ctest's JUnit report {junit}: {e}")
    if not cases:
        sys.exit(f"check_skips: {junit} lists no test case; did ctest run?")

    allowed, refused = [], []
    for case in cases:
        name = case.get("name", "?")
        out = case.findtext("system-out") or ""
        skipped = (case.get("status") in ("notrun", "disabled") or case.find("skipped") is not None
                   or re.search(r"^\[  SKIPPED \] ", out, re.M) is not None)
        if not skipped:
            continue
        message = skip_message(out)
        entry = next((e for e in allow if fnmatch.fnmatchcase(name, e["glob"]) and e["text"] in message), None)
        if entry:
            entry["used"] += 1
            allowed.append((name, entry))
        else:
            refused.append((name, message or "(no gtest skip message in ctest's output; status "
                            + case.get("status", "?") + ")"))

    print(f"check_skips: {len(cases)} tests, {len(allowed) + len(refused)} skipped, {len(allowed)} of them allowed")
    for e in allow:
        if e["used"]:
            print(f"  allowed: {e['used']} x {e['glob']} ({e['why']})")
    for e in allow:
        if not e["used"]:
            print(f"  note: {e['where']} allows {e['glob']} to skip; no skip matched it")
    if refused:
        print(f"check_skips: {len(refused)} tests skipped that must run here (not in the allow-list):")
        for name, message in refused:
            print(f"  {name}: {message}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
