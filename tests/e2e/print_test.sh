#!/usr/bin/env bash
# End-to-end: certificate pages printed by a browser are two A4 pages. Prints
# with headless Chromium and counts the pages with pdfinfo (poppler-utils):
# the sample cr10 with notes on its face and a long sail inventory, and an
# imported certificate with its national scoring options. Skips without them.
# print_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$1
src=$2
browser=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
[ -n "$browser" ] || { echo "SKIP: no Chromium to print with (chromium, chromium-browser, google-chrome)"; exit 77; }
command -v pdfinfo >/dev/null || { echo "SKIP: pdfinfo (poppler-utils) is not installed"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$src/tests/e2e/lib.sh"

# cr10 with six more sails: the inventory of a boat that races hard.
boat=$work/boat.txtpb
awk '{ print } /^sails [{]/ {
  for (i = 2; i <= 4; ++i) {
    printf "  headsails { name: \"J%d\" hlu_m: 12.4 hlp_m: %.2f hqw_m: 2.6 hhw_m: 1.7 htw_m: 0.9 huw_m: 0.45 hhb_m: 0.05 }\n", i, 4.0 - 0.2 * i
    printf "  spinnakers { name: \"A%d\" kind: SPINNAKER_KIND_ASYMMETRIC tack: SPINNAKER_TACK_CENTRELINE slu_m: 12.6 sle_m: 11.8 sfl_m: %.2f shw_m: 6.2 }\n", i, 7.0 - 0.1 * i
  }
}' "$src/pipelines/sample-fleet/cr10/boat.txtpb" >"$boat"
hull=$src/tests/data/rating/cr10_rating_hull.txtpb
expect_rc 0 "$bin/riganal" "$boat" "$src/tests/data/rig/cr10_hull.txtpb" -o "$work/rig.pb"
expect_rc 0 "$bin/../test-bin/write_synthetic_polar" "$work/polar.pb"
expect_rc 2 "$bin/da-nmp" "$work/polar.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/rated.pb" --allow-mixed
expect_rc 2 "$bin/certify" "$work/rated.pb" "$hull" "$work/rig.pb" "$boat" -o "$work/cert.pb" --allow-mixed \
  --html "$work/cert.html" --issue-date 2026-05-02
expect_in "$work/cert.html" "On board: 1 mainsail, 5 jibs, 4 spinnakers."
expect_in "$work/cert.html" "Read before use"
expect_rc 2 "$bin/orcfeed" import "$src/tests/data/feed/fin-excerpt.json" -o "$work/feed" --html

printed() {  # printed HTML: prints it to HTML.pdf, checks two A4 pages
  local pdf=${1%.html}.pdf
  "$browser" --headless --no-sandbox --disable-gpu --user-data-dir="$work/profile" --no-pdf-header-footer \
    --print-to-pdf="$pdf" "file://$1" >"$work/browser.log" 2>&1
  [ -s "$pdf" ] || { cat "$work/browser.log" >&2; fail "$browser printed no $pdf"; }
  pdfinfo "$pdf" >"$work/pdfinfo.txt" || fail "pdfinfo cannot read $pdf"
  expect_in "$work/pdfinfo.txt" "(A4)"
  grep -qE '^Pages: +2$' "$work/pdfinfo.txt" || { cat "$work/pdfinfo.txt" >&2; fail "$1 printed to other than 2 pages"; }
}
printed "$work/cert.html"
printed "$work/feed/04140004VE8.html"
echo "print: the certificates print to two A4 pages"
