#!/usr/bin/env bash
# The review page in a real headless Chromium: the DOM after scripts ran holds every file, every
# change row with its rule link, and the diagnostics; a screenshot is taken and checked to be a
# non-blank 1400x900 PNG (kept in WORK/review.png for a human to look at).
#   review_browser.sh REVIEW_RENDER WORK [EXPORT OUT [RENDER_OPTION...]]   (default: the fixture)
# Exit 77 (skipped) when no chromium is installed.
set -euo pipefail
render=$1 work=$2
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIP: chromium not installed (tools/setup.sh installs it)"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
if [ $# -ge 4 ]; then
  export_dir=$3 out_dir=$4
  shift 4
  options=("$@")
else
  "$render" --fixture "$work/fixture"
  export_dir=$work/fixture/export out_dir=$work/fixture/out
  options=(--fixture-rules)
fi
"$render" "$export_dir" "$out_dir" "$work/review.html" "${options[@]}"

profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
browse() {
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" "$@" 2>"$work/chromium.log"
}
browse --dump-dom --window-size=1400,900 "file://$work/review.html" >"$work/dom.html"
browse --screenshot="$work/review.png" --window-size=1400,900 "file://$work/review.html" >/dev/null

python3 - "$work" "$out_dir/gc2cl-report.json" <<'PY'
import json, re, struct, sys
work, report_path = sys.argv[1], sys.argv[2]
dom = open(f"{work}/dom.html", encoding="utf-8").read()
report = json.load(open(report_path, encoding="utf-8"))
failures = []
def check(ok, what):
    if not ok:
        failures.append(what)

root = re.search(r"<html([^>]*)>", dom)
check(root is not None, "no <html> element in the DOM")
attrs = dict(re.findall(r'data-(\w+)="(\w+)"', root.group(1) if root else ""))
check(attrs.get("overflow") == "no", "the page is wider than a 1400 px window (a pane does not scroll)")
files = [f["source"] if "source" in f else f.get("path") for f in report["files"]]
check(attrs.get("files") == str(len(files)), f"script saw {attrs.get('files')} files, report has {len(files)}")
check(attrs.get("diagnostics") == str(len(report.get("diagnostics", []))), "diagnostic count differs")
for f in files:
    check(f'data-path="{f}"' in dom, f"file {f} not on the page")
# Every recorded edit is a change row whose rule cell names its rule.
rows = re.findall(r'<tr class="change" id="[^"]+"><td>\d+</td><td>(.*?)</td>', dom)
check(attrs.get("changes") == str(len(rows)), "change rows counted by script and by DOM differ")
prov = report.get("provenance", {})
records = [r for lst in prov.values() for r in lst] if isinstance(prov, dict) else prov
edits = [r["rule"] for r in records if r.get("rule")]
if edits:
    rules_on_rows = [re.sub(r"<[^>]+>", "", r) for r in rows]
    check(sorted(rules_on_rows) == sorted(edits), f"rows name {sorted(rules_on_rows)}, report {sorted(edits)}")
check(len(re.findall(r'<a class="c ', dom)) >= len(rows), "fewer highlighted spans than changes")
check('id="summary"' in dom and 'id="sum-kernels-translated"' in dom, "summary missing")

png = open(f"{work}/review.png", "rb").read()
check(png[:8] == b"\x89PNG\r\n\x1a\n", "screenshot is not a PNG")
width, height = struct.unpack(">II", png[16:24])
check((width, height) == (1400, 900), f"screenshot is {width}x{height}")
# A blank white 1400x900 page compresses to under 10 kB; the summary and tables are far more.
check(len(png) > 30000, f"screenshot looks blank ({len(png)} bytes)")
for f in failures:
    print("FAIL:", f)
print(f"review page: {attrs.get('files')} files, {attrs.get('changes')} changes, "
      f"{attrs.get('diagnostics')} diagnostics; screenshot {width}x{height}, {len(png)} bytes")
sys.exit(1 if failures else 0)
PY
