"""Totals of every test case behind ctest's entries, read from ctest's log: GoogleTest's
"[  PASSED  ] N tests." lines and each pytest run's closing line (the Python suite and one per
Blender). Prints which Blender each suite ran on and a closing line "total: N passed, N failed,
N skipped" (a missing Blender counts as a failure only through ctest's own status)."""

import re
import sys
from pathlib import Path


def main(log_path):
    text = Path(log_path).read_text(errors="replace") if Path(log_path).exists() else ""
    totals = {"passed": 0, "failed": 0, "skipped": 0}
    for kind, count in re.findall(r"^\[\s+(PASSED|FAILED|SKIPPED)\s+\] (\d+) tests?", text, re.M):
        totals[kind.lower()] += int(count)
    for line in re.findall(r"^=*\s*(\d+ (?:passed|failed|skipped|errors?|deselected).*) in [\d.]+s\b", text, re.M):
        for count, kind in re.findall(r"(\d+) (passed|failed|skipped|errors?)", line):
            totals["failed" if kind.startswith("error") else kind] += int(count)
    for line in re.findall(r"^=== (Blender .*?) ===$", text, re.M):
        print(f"  {line}")
    for line in sorted(set(re.findall(r"^(SKIPPED: Blender .*)$", text, re.M))):
        print(f"  {line}")
    print(f"total: {totals['passed']} passed, {totals['failed']} failed, {totals['skipped']} skipped")


if __name__ == "__main__":
    main(sys.argv[1])
