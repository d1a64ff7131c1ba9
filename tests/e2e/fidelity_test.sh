#!/usr/bin/env bash
# Fidelity against ORC's published certificates (docs/fidelity.md): a fixed
# sample of 20 certificates of the shared 2026 feed (every other boat of
# sample A) made into boats by orcfeed boats, through every stage with
# Makefile.fleet, and the computed speeds and GPH compared with the
# published ones by scripts/fidelity-table.py. Fails when fidelity regresses
# past the tolerances below (each a margin over the figures of the commit
# that set it, small against the gaps the readings of docs/fidelity.md
# closed: the GPH was 7 % slow at the median, the beat 13-20 %).
# Skipped (77) without the shared feed: a user's clone has none.
# Usage: fidelity_test.sh SOURCE_DIR BUILD_DIR
set -u
src=$1
build=$2
bin=$build/bin
feeds=$src/../shared/data/orc-feed-2026
[ -d "$feeds" ] || { echo "SKIP: $feeds is absent (the shared ORC feed)"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$src/tests/e2e/lib.sh"

sample="FIN.json:02920004UKR SUI.json:03080004J9S SUI.json:03080004NP5 SUI.json:03080004WII
CRO.json:03620004B1C CRO.json:03620004J6Q CRO.json:03620004LWM CRO.json:03620004R4M
FIN.json:04140004IKM FIN.json:04140004O3H FIN.json:04140004QL7 FIN.json:04140004S6Q
FIN.json:04140004TQV FIN.json:04140004VPT EST.json:04340004OKP EST.json:04340004RV1
EST.json:04340004VR6 IRL.json:051800048EP IRL.json:05180004IDK IRL.json:05180004SLK"
for feed in $(echo "$sample" | tr ' ' '\n' | cut -d: -f1 | sort -u); do
  refs=$(echo "$sample" | tr ' ' '\n' | grep "^$feed:" | cut -d: -f2)
  # shellcheck disable=SC2086
  "$bin/orcfeed" boats "$feeds/$feed" -o "$work/fleet" -j 2 -q --ref $refs
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || fail "orcfeed boats $feed exited $rc"
done
[ "$(find "$work/fleet" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 20 ] ||
  fail "orcfeed boats made $(find "$work/fleet" -mindepth 1 -maxdepth 1 -type d | wc -l) of the 20 boats"
make -s -f "$src/Makefile.fleet" FLEET="$work/fleet" OUT="$work/out" BUILD="$build" -j2 \
  > "$work/make.log" 2>&1 || { tail -20 "$work/make.log" >&2; fail "the fleet run failed"; }
expect_rc 0 "$bin/fleet-report" "$work/out" -o "$work/report.html" --csv "$work/report.csv" -q
python3 "$src/scripts/fidelity-table.py" --orcdump "$bin/orcdump" "$work/fleet" "$work/out" ||
  fail "fidelity-table.py failed"
python3 "$src/scripts/fidelity-table.py" --orcdump "$bin/orcdump" "$work/fleet" "$work/out" --csv \
  > "$work/cells.csv" || fail "fidelity-table.py --csv failed"

python3 - "$work/report.csv" "$work/cells.csv" <<'PY' || fail "fidelity regressed (see above)"
import csv, statistics, sys
report = list(csv.DictReader(open(sys.argv[1])))
cells = list(csv.DictReader(open(sys.argv[2])))
bad = []
def check(what, value, limit):
    print(f"{what}: {value:.2f} (limit {limit})")
    if not abs(value) <= limit:
        bad.append(what)
gph = [abs(float(r["GPH_delta_pct"])) for r in report if r["GPH_delta_pct"]]
if len(gph) != 20:
    bad.append(f"{len(gph)} of 20 boats compared")
else:
    check("GPH median |error| %", statistics.median(gph), 1.5)
    # The 90th percentile, not the worst: the sample's Infiniti 52 sails with
    # a DSS foil, which vpp-solve does not model yet (README).
    check("GPH 90th percentile |error| %", sorted(gph)[17], 4.5)
by = {}
for c in cells:
    by.setdefault((c["column"], int(c["tws_kt"])), []).append(float(c["speed_error_pct"]))
for tws in (6, 8, 10, 12, 14, 16, 20):
    check(f"beat VMG median error at {tws} kt %", statistics.median(by[("beat", tws)]), 6.0)
    check(f"run VMG median error at {tws} kt %", statistics.median(by[("run", tws)]), 3.0)
every = [abs(x) for v in by.values() for x in v]
check("median |speed error| over all cells %", statistics.median(every), 3.2)
if bad:
    print("regressed: " + "; ".join(bad))
    sys.exit(1)
PY
echo "fidelity: pass"
