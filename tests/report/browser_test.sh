#!/usr/bin/env bash
# The report in a real browser: a small study run by the real binary, its index.html loaded from file://
# in headless Chromium (check_report_browser.py). Screenshots stay in ARTEFACTS for a human to look at.
#   browser_test.sh WEARPLACE_BINARY SOURCE_DIR ARTEFACTS
# Exit 77 (ctest: skipped, said loudly) when Chromium, its driver or Selenium is missing, except under
# CI=true, where that is a failure.
set -euo pipefail
binary=$1 source=$2 artefacts=$3
if ! command -v chromium >/dev/null; then
  echo "SKIPPED: chromium is not installed (scripts/install-deps.sh --test installs it)" >&2
  [ "${CI:-}" = true ] && exit 1
  exit 77
fi
work=$(mktemp -d /tmp/wearplace-browser-XXXXXX)
trap 'rm -rf "$work"' EXIT
"$binary" run "$source/tests/data/small_study.yaml" --out "$work/out" --threads 2 --quiet --views-per-trajectory --pdf
# the PDF through the same Chromium: a whole PDF file (its objects are compressed: no page count here)
head -c 5 "$work/out/report.pdf" | grep -q '%PDF-' || { echo "FAIL: report.pdf is not a PDF" >&2; exit 1; }
tail -c 32 "$work/out/report.pdf" | grep -aq '%%EOF' || { echo "FAIL: report.pdf is cut short" >&2; exit 1; }
size=$(stat -c %s "$work/out/report.pdf")
[ "$size" -gt 100000 ] || { echo "FAIL: report.pdf has only $size bytes" >&2; exit 1; }
echo "report.pdf: $size bytes"
rm -rf "$artefacts" && mkdir -p "$artefacts"
cp "$work/out/report.pdf" "$artefacts/"  # (before the compare below, which removes the PDF it outdates)
# a recording of B (the simulation's own motion at 125 Hz, twice, the torques at 0.8 of the model's) compared
# into the folder, for the report's section 9
"$binary" inspect "$source/tests/data/small_study.yaml" --trajectory A1 --at 0,-0.3,-0.3 > "$work/b.csv" 2>/dev/null
/usr/bin/python3 - "$work/b.csv" "$work/b.log" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
names = ["timestamp"] + [f"{f}_{j}" for f in ("actual_q", "actual_qd", "target_moment") for j in range(6)]
with open(sys.argv[2], "w") as out:
    out.write(" ".join(names) + "\n")
    for rep in range(2):
        for r in rows:
            t = 100.0 + rep * 10.0 + float(r["t"])
            values = [r[f"q{j}"] for j in range(1, 7)] + [r[f"qd{j}"] for j in range(1, 7)] + [str(0.8 * float(r[f"tau{j}"])) for j in range(1, 7)]
            out.write(" ".join([f"{t:.6f}"] + values) + "\n")
PY
"$binary" compare "$work/out" --trajectory A1 --log "$work/b.log" --location B
[ ! -e "$work/out/report.pdf" ] || { echo "FAIL: compare left a report.pdf that no longer matches index.html" >&2; exit 1; }
/usr/bin/python3 "$source/tests/report/check_report_browser.py" "$work/out/index.html" "$artefacts"
cp "$work/out/index.html" "$artefacts/"
echo "report and screenshots kept in $artefacts"
