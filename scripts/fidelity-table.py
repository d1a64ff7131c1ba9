#!/usr/bin/env python3
"""Computed speeds against ORC's published ones, as TWS x angle tables.

For a fleet run of boats made from published certificates (orcfeed boats),
reads OUT/<boat>/cert.pb and FLEET/<boat>/published.pb and prints, per
wind speed of the certificate, the median of the signed speed error
(computed speed / published speed - 1, in %) and the 90th percentile of its
magnitude, for the beat VMG, the published fixed angles and the run VMG, and
the median error of the beat and gybe angles in degrees. Positive: computed
faster, or a wider angle.

  scripts/fidelity-table.py --orcdump build/bin/orcdump FLEET OUT [--csv]
"""
import argparse
import json
import os
import statistics
import subprocess


def load(orcdump, path):
    out = subprocess.run([orcdump, "--json", path], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def columns(allowances):
    """{column: {tws: s_per_nm}} and {angle column: {tws: deg}}."""
    a = allowances
    tws = a["wind_speed_kt"]
    times = {"beat": dict(zip(tws, a["beat_s_per_nm"])), "run": dict(zip(tws, a["run_s_per_nm"]))}
    for fixed in a.get("fixed_angles", []):
        times[str(int(fixed["twa_deg"]))] = dict(zip(tws, fixed["s_per_nm"]))
    angles = {"beat_angle": dict(zip(tws, a["beat_angle_deg"])),
              "gybe_angle": dict(zip(tws, a["gybe_angle_deg"]))}
    return times, angles


def percentile(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(p * len(v)))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--orcdump", required=True)
    ap.add_argument("fleet")
    ap.add_argument("out")
    ap.add_argument("--csv", action="store_true", help="one line per boat, column and wind speed")
    args = ap.parse_args()

    errors = {}  # (column, tws) -> [pct]
    angle_errors = {}
    rows = []
    boats = 0
    for boat in sorted(os.listdir(args.out)):
        cert = os.path.join(args.out, boat, "cert.pb")
        published = os.path.join(args.fleet, boat, "published.pb")
        if not (os.path.isfile(cert) and os.path.isfile(published)):
            continue
        ours, ours_angles = columns(load(args.orcdump, cert)["allowances"])
        theirs, theirs_angles = columns(load(args.orcdump, published)["allowances"])
        boats += 1
        for col, by_tws in theirs.items():
            for tws, t in by_tws.items():
                mine = ours.get(col, {}).get(tws)
                if not mine or not t:
                    continue
                pct = 100 * (t / mine - 1)  # speed ratio is the inverse of the time ratio
                errors.setdefault((col, tws), []).append(pct)
                rows.append((boat, col, tws, pct))
        for col, by_tws in theirs_angles.items():
            for tws, deg in by_tws.items():
                mine = ours_angles.get(col, {}).get(tws)
                if mine and deg:
                    angle_errors.setdefault((col, tws), []).append(mine - deg)

    if args.csv:
        print("boat,column,tws_kt,speed_error_pct")
        for boat, col, tws, pct in rows:
            print(f"{boat},{col},{tws},{pct:.2f}")
        return

    fixed = sorted({c for (c, _) in errors if c not in ("beat", "run")}, key=float)
    cols = ["beat"] + fixed + ["run"]
    winds = sorted({tws for (_, tws) in errors})
    print(f"{boats} boats; speed error in % (computed / published - 1): median [90th percentile of |error|]")
    print("TWS  " + "".join(f"{c:>13}" for c in cols) + "   beat-angle  gybe-angle")
    for tws in winds:
        line = f"{tws:>3}  "
        for c in cols:
            v = errors.get((c, tws))
            line += f"{statistics.median(v):+6.1f} [{percentile([abs(x) for x in v], 0.9):4.1f}]" if v else " " * 13
        for c in ("beat_angle", "gybe_angle"):
            v = angle_errors.get((c, tws))
            line += f"   {statistics.median(v):+7.1f}°" if v else " " * 11
        print(line)
    every = [abs(x) for v in errors.values() for x in v]
    if every:
        print(f"all cells: median |error| {statistics.median(every):.1f} %, "
              f"90th percentile {percentile(every, 0.9):.1f} %")


if __name__ == "__main__":
    main()
