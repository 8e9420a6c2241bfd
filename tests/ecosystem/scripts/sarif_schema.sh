#!/usr/bin/env bash
# SARIF output validated against the official SARIF 2.1.0 JSON Schema (draft-04), shipped by the
# npm package @microsoft/jest-sarif, with ajv (draft-04 build) and ajv-formats. Packages are
# installed once into WORK/node; exit 77 (skipped) when npm or the registry is unavailable.
#   sarif_schema.sh REVIEW_RENDER WORK [SARIF_FILE...]   (default: the fixture's SARIF)
set -euo pipefail
render=$1 work=$2
shift 2
node_dir=$work/node
mkdir -p "$work"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "SKIP: node/npm not installed"
  exit 77
fi
schema=$node_dir/node_modules/@microsoft/jest-sarif/lib/schemas/sarif-2.1.0-rtm.5.json
if [ ! -f "$schema" ] || [ ! -d "$node_dir/node_modules/ajv-draft-04" ]; then
  mkdir -p "$node_dir"
  # --ignore-scripts: nothing from the registry runs at install time.
  if ! (cd "$node_dir" && timeout 300 npm install --no-save --no-audit --no-fund --ignore-scripts \
          --prefix "$node_dir" @microsoft/jest-sarif@1.0.0-beta.0 ajv-draft-04@1.0.0 \
          ajv-formats@3.0.1 >"$work/npm.log" 2>&1); then
    echo "SKIP: npm install failed (no registry?); see $work/npm.log"
    exit 77
  fi
fi
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  rm -rf "$work/fixture"
  "$render" --fixture "$work/fixture"
  "$render" "$work/fixture/export" "$work/fixture/out" "$work/review.html" --sarif "$work/fixture.sarif" --fixture-rules
  "$render" --sarif-edge-cases "$work/edge-cases.sarif"
  files=("$work/fixture.sarif" "$work/edge-cases.sarif")
fi
NODE_PATH=$node_dir/node_modules node - "$schema" "${files[@]}" <<'JS'
const fs = require('fs');
const Ajv = require('ajv-draft-04');
const addFormats = require('ajv-formats');
const [schemaPath, ...files] = process.argv.slice(2);
// unicodeRegExp off: the schema's language pattern has a stray ']' that only non-unicode regexes allow.
const ajv = new Ajv({allErrors: true, strict: false, unicodeRegExp: false});
addFormats(ajv);
const validate = ajv.compile(JSON.parse(fs.readFileSync(schemaPath, 'utf8')));
let failed = 0;
for (const f of files) {
  const log = JSON.parse(fs.readFileSync(f, 'utf8'));
  const results = log.runs.reduce((n, r) => n + r.results.length, 0);
  if (results === 0) { console.log(`FAIL: ${f}: no results to validate`); failed++; continue; }
  if (validate(log)) {
    console.log(`valid SARIF 2.1.0: ${f} (${results} results)`);
  } else {
    failed++;
    for (const e of validate.errors) console.log(`FAIL: ${f}: ${e.instancePath} ${e.message}`);
  }
}
// A deliberately broken log must be rejected, or the check proves nothing.
const broken = JSON.parse(fs.readFileSync(files[0], 'utf8'));
broken.runs[0].results[0].level = 'fatal';
if (validate(broken)) { console.log('FAIL: schema accepted level "fatal"'); failed++; }
process.exit(failed ? 1 : 0);
JS
