#!/usr/bin/env python3
"""Writes the large tables of the hydro rules data (lib/rules/orc-2026.txtpb)
from their sources, as protobuf text to paste into the hydro section, and
checks that the rules file still holds what the sources give:

  hydro_tables.py rr-surfaces ../shared/data/orc-rules/rr-surfaces-2013.csv
      the 24 RR surfaces of 6.3.1 (2013 edition), one LVR row per line;
  hydro_tables.py network ../shared/reference/orc-vpp-2026.txt
      the first network of Appendix B, with the lost Layer 1 weight
      (row 4) restored as 0 at position 2 (see stand_ins);
  hydro_tables.py wave-energy
      the Figure 6.14 stand-in baselines (see stand_ins);
  hydro_tables.py check lib/rules/orc-2026.txtpb [SHARED_DIR]
      every table above, regenerated, must appear verbatim in the rules
      file. The wave-energy baselines need no source; the other two are
      checked when SHARED_DIR (default: ../shared beside the checkout, or
      $ORC_SHARED_DIR) holds their sources, and skipped with a message when
      not. Exit 0 when all checked tables match, 1 when one is stale (edit
      the rules file or the script so that they agree), 77 when no table
      could be checked.

The data live in the txtpb; this script documents how they were made and
keeps them honest.
"""
import contextlib
import csv
import io
import math
import os
import sys


def rr_surfaces(path):
    rows = list(csv.reader(open(path, newline="")))
    out, lvr, btr = [], None, None
    i = 0
    while i < len(rows):
        row = rows[i]
        if row and "RRmult" in row[0]:
            fn = float(row[2])
            head = [float(x) for x in rows[i + 1][1:] if x != ""]
            grid = [rows[i + 2 + k] for k in range(41)]
            rows_lvr = [float(r[0]) for r in grid]
            if btr is None:
                btr, lvr = head, rows_lvr
            assert head == btr and rows_lvr == lvr, "grids differ between blocks"
            out.append(f"    surfaces {{ fn: {fn:g}")
            for r in grid:
                values = ", ".join(r[1:42])
                out.append(f"      rr: [{values}]  # LVR {float(r[0]):.2f}")
            out.append("    }")
            i += 43
        else:
            i += 1
    assert len(out) == 24 * 43
    print("    lvr: [" + ", ".join(f"{x:g}" for x in lvr) + "]")
    print("    btr: [" + ", ".join(f"{x:g}" for x in btr) + "]")
    print("\n".join(out))


def network(path):
    lines = open(path, encoding="utf-8").read().split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("! ZeroToOne"))
    norm = [l.split() for l in lines[start + 1:start + 16]]
    layer1 = [i for i, l in enumerate(lines) if l.strip() == "Layer 1"]
    w_at, b_at = layer1[0], layer1[1]

    def block(at, n):
        return [[float(x) for x in lines[at + k].split()] for k in range(n)]

    weights = [block(w_at + 1, 8), block(w_at + 10, 5), block(w_at + 16, 3), block(w_at + 20, 1)]
    biases = [[float(x) for x in lines[b_at + 2 * k + 1].split()] for k in range(4)]
    assert len(weights[0][3]) == 13
    weights[0][3].insert(1, 0.0)  # the lost weight (stand-in)
    names = ["FN", "LVR", "LVR4", "LVR6", "BTR", "LSM1RATIOXYA", "LSM4RATIOXYA",
             "LSM1RATIOXYB", "LSM4RATIOXYB", "X_MAX_SECT_AREA", "LCB", "LCF", "CWPA", "CM"]
    print('    networks {')
    print('      name: "Appendix B network 1 (14-8-5-3-1, tanh)"')
    print("      inputs: [" + ", ".join(f'"{n}"' for n in names) + "]")
    print("      input_min: [" + ", ".join(n[1] for n in norm[:14]) + "]")
    print("      input_range: [" + ", ".join(n[3] for n in norm[:14]) + "]")
    print(f"      output_min: {norm[14][1]}  output_range: {norm[14][3]}")
    sizes = [14, 8, 5, 3, 1]
    for k in range(4):
        act = "linear" if k == 3 else "tanh"
        print(f'      layers {{ activation: "{act}"  inputs: {sizes[k]}  outputs: {sizes[k + 1]}')
        for r in weights[k]:
            assert len(r) == sizes[k]
            print("        weights: [" + ", ".join(f"{x:.8e}" for x in r) + "]")
        print("        biases: [" + ", ".join(f"{x:.8e}" for x in biases[k]) + "]")
        print("      }")
    print("    }")


def wave_energy():
    # Eq 6.47's linear law with its dimple, normalised to 1 at 10 kt on the
    # linear law (TWS / 10), the dimple moved to higher winds for shorter
    # boats (TWS divided by s inside the dimple term). Nothing is fitted: a
    # factor on s fitted on certificates (1.45, 2026-12-25) was withdrawn
    # when the hull side area was read as eq 5.28's integral
    # (docs/fidelity.md items 3 and 11).
    for length, s in ((25, 1.35), (45, 1.2), (75, 1.1)):
        tws = list(range(0, 32, 2))
        energy = [t / 10 * (1 - 0.8375 * 1.174 ** (-0.00248 * (t / s) ** 3.5)) for t in tws]
        print(f"    baselines {{ length_ft: {length}")
        print("      tws_kt: [" + ", ".join(str(t) for t in tws) + "]")
        print("      energy: [" + ", ".join(f"{e:.4f}" for e in energy) + "] }")


def generated(kind, source=None):
    """The text a command prints, as a string."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        {"rr-surfaces": rr_surfaces, "network": network, "wave-energy": wave_energy}[kind](
            *([source] if source else []))
    return out.getvalue()


def check(rules_path, shared=None):
    here = os.path.dirname(os.path.abspath(__file__))
    if shared is None:
        shared = os.environ.get("ORC_SHARED_DIR") or os.path.join(here, "..", "..", "shared")
    rules = open(rules_path, encoding="utf-8").read()
    tables = [
        ("wave-energy", None),
        ("rr-surfaces", os.path.join(shared, "data", "orc-rules", "rr-surfaces-2013.csv")),
        ("network", os.path.join(shared, "reference", "orc-vpp-2026.txt")),
    ]
    checked, stale = 0, 0
    for kind, source in tables:
        if source is not None and not os.path.exists(source):
            print(f"hydro_tables: {kind}: skipped, {source} is not present")
            continue
        text = generated(kind, source)
        checked += 1
        if text in rules:
            print(f"hydro_tables: {kind}: {rules_path} holds it ({text.count(chr(10))} lines)")
            continue
        stale += 1
        first = next(line for line in text.splitlines() if line not in rules)
        print(f"hydro_tables: {kind}: {rules_path} is stale; first line it lacks:\n  {first[:160]}\n"
              f"  regenerate with: scripts/hydro_tables.py {kind} {source or ''}".rstrip())
    if stale:
        return 1
    return 0 if checked else 77


if __name__ == "__main__":
    kind = sys.argv[1] if len(sys.argv) > 1 else ""
    if kind == "rr-surfaces":
        rr_surfaces(sys.argv[2])
    elif kind == "network":
        network(sys.argv[2])
    elif kind == "wave-energy":
        wave_energy()
    elif kind == "check":
        sys.exit(check(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None))
    else:
        sys.exit("usage: hydro_tables.py rr-surfaces CSV | network SPEC | wave-energy | "
                 "check RULES [SHARED_DIR]")
