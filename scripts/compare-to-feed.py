#!/usr/bin/env python3
"""Computed certificates beside the published ones of similar boats.

For each cert.pb given, the boats of ORC's 2026 feed (JSON files) of
similar size: LOA within 10 %, measurement displacement within 25 % and
main + jib area within 20 %, with a spinnaker of the same kind (symmetric
or asymmetric). Prints the range of their GPH and of their beat and run
VMG at 8, 12 and 16 kt beside the computed ones, and whether the computed
value falls inside the published range.

  scripts/compare-to-feed.py --orcdump build/bin/orcdump \
      --feed ../shared/data/orc-feed-2026/FIN.json --feed ... out/fleet/*/cert.pb
"""
import argparse
import json
import statistics
import subprocess


def load_feed(paths):
    boats = []
    for path in paths:
        with open(path) as f:
            boats += json.load(f)["rms"]
    return boats


def computed(orcdump, path):
    c = json.loads(subprocess.run([orcdump, "--json", path], check=True, capture_output=True, text=True).stdout)
    return c


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--orcdump", required=True)
    ap.add_argument("--feed", action="append", required=True, help="a feed JSON file (repeat the option)")
    ap.add_argument("certs", nargs="+")
    args = ap.parse_args()
    feed = load_feed(args.feed)
    winds = [6, 8, 12, 16, 20]
    for path in args.certs:
        c = computed(args.orcdump, path)
        data = c["data"]
        loa, dspl = data["loa_m"], data["displacement_kg"]
        sails = data.get("area_main_m2", 0) + data.get("area_jib_m2", 0)
        asym = data.get("area_asymmetric_m2", 0) > data.get("area_symmetric_m2", 0)
        gph = c["scoring"]["gph_s_per_nm"]
        a = c["allowances"]
        ours = {k: dict(zip(a["wind_speed_kt"], a[f"{k}_s_per_nm"])) for k in ("beat", "run")}
        similar = []
        for b in feed:
            try:
                b_sails = (b["Area_Main"] or 0) + (b["Area_Jib"] or 0)
                b_asym = (b["Area_Asym"] or 0) > (b["Area_Sym"] or 0)
                if (abs(b["LOA"] / loa - 1) <= 0.10 and abs(b["Dspl_Measurement"] / dspl - 1) <= 0.25
                        and abs(b_sails / sails - 1) <= 0.20 and b_asym == asym and b["GPH"]):
                    similar.append(b)
            except (KeyError, TypeError, ZeroDivisionError):
                continue
        name = path.split("/")[-2] if "/" in path else path
        print(f"{name}: LOA {loa:.2f} m, {dspl:.0f} kg, main+jib {sails:.1f} m2, "
              f"{'asymmetric' if asym else 'symmetric'}: {len(similar)} similar published boats")
        if not similar:
            continue

        def line(label, value, published):
            published = sorted(published)
            inside = published[0] <= value <= published[-1]
            med = statistics.median(published)
            print(f"  {label:<12} {value:7.1f}  published {published[0]:7.1f} .. {med:7.1f} .. {published[-1]:7.1f}"
                  f"  ({100 * (med / value - 1):+5.1f} % speed vs median){'' if inside else '  OUTSIDE'}")

        line("GPH", gph, [b["GPH"] for b in similar])
        for k, key in (("beat", "Beat"), ("run", "Run")):
            for w in winds:
                i = similar[0]["Allowances"]["WindSpeeds"].index(w)
                line(f"{k} {w} kt", ours[k][w], [b["Allowances"][key][i] for b in similar])
        print("  e.g. " + ", ".join(sorted({str(b.get("Class") or b.get("YachtName")) for b in similar})[:8]))


if __name__ == "__main__":
    main()
