#!/usr/bin/env python3
"""Worksheet: Rr / W of the canoe body's neural network (6.3.2, Appendix B),
worked independently of lib/hydro/rr_network.cc for tests/hydro/rr_network_test.cc.

The network's weights are read from lib/rules/orc-2026.txtpb (which
scripts/hydro_tables.py checks against Appendix B, with the lost Layer 1
weight restored as 0, see ERRATA.md); everything else is written here as
the text prints it: Table 6.2's ranges, the CWPA range that grows with Fn,
the lower Fn bound 0.18 with linear interpolation to 0 below it, and the
ERRATA reading of the output as Rr / (W Fn^2).

Prints one `KEY VALUE` line per value a test cites
(scripts/check-test-literals.py runs it and compares).
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rules_txtpb import load, one  # noqa: E402

NAMES = ["FN", "LVR", "LVR4", "LVR6", "BTR", "LSM1RATIOXYA", "LSM4RATIOXYA", "LSM1RATIOXYB",
         "LSM4RATIOXYB", "X_MAX_SECT_AREA", "LCB", "LCF", "CWPA", "CM"]
# Table 6.2, as printed (Fn and CWPA have ranges of their own).
TABLE_6_2 = {"LVR": (4.1, 9.0), "LVR4": (4.5, 9.0), "LVR6": (4.3, 9.0), "BTR": (3.1, 9.5),
             "LSM1RATIOXYA": (0.0020, 0.0130), "LSM4RATIOXYA": (0.0028, 0.0192),
             "LSM1RATIOXYB": (0.0020, 0.0106), "LSM4RATIOXYB": (0.0024, 0.0156),
             "X_MAX_SECT_AREA": (0.45, 0.75), "LCB": (0.49, 0.60), "LCF": (0.51, 0.61),
             "CM": (0.58, 0.82)}
FN_MIN = 0.18


def clamp(x, lo, hi):
    return min(max(x, lo), hi)


def cwpa_max(fn):
    """0.725 below Fn 0.34, rising linearly to 0.77 at Fn 0.36, then 0.77."""
    if fn <= 0.34:
        return 0.725
    if fn >= 0.36:
        return 0.77
    return 0.725 + (fn - 0.34) / (0.36 - 0.34) * (0.77 - 0.725)


def forward(net, x):
    """One network's output for the inputs x (a dict by name)."""
    a = [(x[name] - lo) / rng for name, lo, rng in
         zip(net["inputs"], net["input_min"], net["input_range"])]
    for layer in net["layers"]:
        n_in, n_out = one(layer, "inputs"), one(layer, "outputs")
        w, b = layer["weights"], layer["biases"]
        out = []
        for o in range(n_out):
            s = b[o]
            for i in range(n_in):
                s += w[o * n_in + i] * a[i]
            out.append(math.tanh(s) if one(layer, "activation") == "tanh" else s)
        a = out
    return a[0] * one(net, "output_range") + one(net, "output_min")


def rr_per_weight(networks, inputs):
    x = dict(zip(NAMES, inputs))
    fn = max(x["FN"], 0.0)
    x["FN"] = max(fn, FN_MIN)
    for name, (lo, hi) in TABLE_6_2.items():
        x[name] = clamp(x[name], lo, hi)
    x["CWPA"] = clamp(x["CWPA"], 0.61, cwpa_max(x["FN"]))
    mean = sum(forward(net, x) for net in networks) / len(networks)
    rr = max(mean, 0.0) * x["FN"] ** 2  # ERRATA: the output is Rr / (W Fn^2)
    return rr * fn / FN_MIN if fn < FN_MIN else rr


def typical(fn, **changes):
    """The ERRATA's reference cruiser-racer (tests/hydro/rr_network_test.cc's Typical)."""
    values = [fn, 5.5, 5.72, 5.61, 4.5, 0.0075, 0.011, 0.0063, 0.009, 0.55, 0.535, 0.56, 0.69, 0.70]
    for name, value in changes.items():
        values[NAMES.index(name)] = value
    return values


def show(key, value):
    print(f"{key} {value!r}")


def main():
    networks = load()["hydro"][0]["rr_network"][0]["networks"]
    for net in networks:
        assert net["inputs"] == NAMES, net["inputs"]
    rr = lambda inputs: rr_per_weight(networks, inputs)  # noqa: E731
    show("typical_fn040", rr(typical(0.40)))
    # Inputs beyond Table 6.2 held at its ends.
    show("held_fn040", rr(typical(0.40, LVR=9.0, BTR=3.1, LCB=0.49, CM=0.82)))
    # CWPA 0.76 against its Fn-dependent upper end.
    show("cwpa076_fn030", rr(typical(0.30, CWPA=0.76)))
    show("cwpa076_fn035", rr(typical(0.35, CWPA=0.76)))
    show("cwpa076_fn040", rr(typical(0.40, CWPA=0.76)))
    show("typical_fn018", rr(typical(0.18)))


if __name__ == "__main__":
    main()
