#!/usr/bin/env python3
"""cert_within_rounding.py ORCDUMP A.cert.pb B.cert.pb: exit 1 (and say where)
when a published number of two certificates differs by more than one unit of
the rounding ORC publishes it at: 0.1 s/NM for allowances and ToD, 0.0001
for ToT, 0.1 degree for angles, 0.01 kt for speeds, 0.001 m for CDL (the
feed's README). Two values either side of a rounding boundary differ by one
unit while their unrounded values hardly differ; more is a real move. The
Provenance and the fine polar the certificate's plot draws are not compared;
every other number must be equal."""
import json
import subprocess
import sys

UNITS = (("_s_per_nm", 0.1), ("/tot", 1e-4), ("_deg", 0.1), ("_kt", 0.01), ("cdl_m", 1e-3))


def load(orcdump, path):
    out = subprocess.run([orcdump, "--json", path], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def unit(path):
    field = path.split("[")[0]
    for suffix, u in UNITS:
        if field.endswith(suffix):
            return u
    return 0.0


def compare(a, b, path, moves):
    if isinstance(a, dict):
        for key in sorted(set(a) | set(b)):
            if key in ("provenance", "polar"):
                continue
            if key not in a or key not in b:
                moves.append(f"{path}/{key}: in one certificate only")
            else:
                compare(a[key], b[key], f"{path}/{key}", moves)
    elif isinstance(a, list):
        if not isinstance(b, list) or len(a) != len(b):
            moves.append(f"{path}: lists of different lengths")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            compare(x, y, f"{path}[{i}]", moves)
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        if not isinstance(b, (int, float)) or abs(a - b) > unit(path) + 1e-9:
            moves.append(f"{path}: {a} against {b}")
    elif a != b:
        moves.append(f"{path}: {a} against {b}")


def main():
    orcdump, first, second = sys.argv[1:4]
    moves = []
    compare(load(orcdump, first), load(orcdump, second), "", moves)
    for m in moves[:20]:
        print(m, file=sys.stderr)
    return 1 if moves else 0


if __name__ == "__main__":
    sys.exit(main())
