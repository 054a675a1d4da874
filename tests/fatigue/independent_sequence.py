#!/usr/bin/env python3
"""Second, independent path for a sequence of records (docs/fatigue.md, "A sequence of records"): each
record's stress history at a node is superposed in plain Python from its own unit-load stresses, load map and
channels CSV (independent_life.py's superposition and reduction), the records' histories are joined in their
order, and the joined history is counted as one repeat (ASTM E1049 of the history rotated to its maximum) with
the first record's S-N curve in closed form. Also prints each record alone and the Miner sum.
Usage: independent_sequence.py S1.csv M1.toml C1.csv [S2.csv M2.toml C2.csv ...] -- NODE [NODE...]
Prints per node: node damage_of_the_sequence damage_record_1 damage_record_2 ... (the worst surface of each)."""
import csv
import math
import os
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from independent_life import astm_rotated_cycles, curve_damage  # noqa: E402


def record_signals(stress_path, map_path, ch_path, nodes):
    """{(node, surface): (element set, [abs max principal stress, MPa])} of one record."""
    lm = tomllib.load(open(map_path, "rb"))
    unit = {"N": 1.0, "kN": 1e3}
    loads = [(l["channel"], l["load_case"], l["p_fea"] * unit[l["unit"]]) for l in lm["load"]]
    rows = list(csv.reader(l for l in open(ch_path) if not l.startswith("#")))
    head = [h.split("[")[0].strip() for h in rows[0]]
    series = {c: [float(r[head.index(c)]) for r in rows[1:]] for c, _, _ in loads}
    pts = {}
    for r in csv.DictReader(l for l in open(stress_path) if not l.startswith("#")):
        nid = int(r["node_id"])
        if nid in nodes:
            p = pts.setdefault((nid, r["surface"]), {"set": r["element_set"], "cases": {}})
            p["cases"][r["load_case"]] = [float(r[k]) for k in
                                          ("sxx_MPa", "syy_MPa", "szz_MPa", "sxy_MPa", "syz_MPa", "sxz_MPa")]
    out = {}
    for key, p in pts.items():
        sig = []
        for t in range(len(rows) - 1):
            s = [0.0] * 6
            for ch, case, pfea in loads:
                f = series[ch][t] / pfea
                for q in range(6):
                    s[q] += p["cases"][case][q] * f
            xx, yy, zz, xy, yz, xz = s
            i1 = xx + yy + zz
            i2 = xx * yy + yy * zz + zz * xx - xy * xy - yz * yz - xz * xz
            root = math.sqrt(max(i1 * i1 / 4 - i2, 0.0))
            hi, lo = i1 / 2 + root, i1 / 2 - root
            sig.append(hi if abs(hi) >= abs(lo) else lo)
        out[key] = (p["set"], sig)
    return out, {s["element_set"]: s["curve"] for s in lm["sn"]}


def damage(sig, curve):
    return sum(n * curve_damage(curve, r) for r, n in astm_rotated_cycles(sig) if r > 0)


def main():
    cut = sys.argv.index("--")
    files, nodes = sys.argv[1:cut], set(int(n) for n in sys.argv[cut + 1:])
    records = [record_signals(*files[i:i + 3], nodes) for i in range(0, len(files), 3)]
    sn = records[0][1]
    worst = {}
    for key in sorted(records[0][0]):
        sset = records[0][0][key][0]
        curve = sn.get(sset, sn.get("*"))
        sigs = [rec[0][key][1] for rec in records]
        d = [damage(sum(sigs, []), curve)] + [damage(s, curve) for s in sigs]
        w = worst.get(key[0])
        if w is None or d[0] > w[0]:
            worst[key[0]] = d
    for nid in sorted(worst):
        print(nid, " ".join(repr(v) for v in worst[nid]))


if __name__ == "__main__":
    main()
