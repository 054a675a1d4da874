#!/usr/bin/env python3
"""The round trip of `railflex job --round-trip` (docs/job.md, "A round trip: loaded one way, empty back"): for
each stress method, the life of the loaded-out / empty-back trip counted as ONE stress history per result point
(`railflex fatigue` on the sequence of the two records, in OUT/round_trip/KIND/) beside the Miner-sum recipe (the
two jobs' damages added per node, each node's worst point in each job), and what the one history adds at the
weak spot: the load/unload (ground-air-ground) cycle between the two static stress states and the cycles across
the two records' junctions.

Usage: job_round_trip.py OUT KIND...   KIND: quasi_static, modal, mode_acc. Reads OUT/loaded/, OUT/empty/ (their
fatigue_nodes.csv) and OUT/round_trip/KIND/fatigue_nodes.csv and fatigue_summary.json; writes
OUT/round_trip/round_trip.json (atomically) and prints one line per kind for `railflex job`.
"""
import csv
import json
import math
import os
import sys

# where each kind's single-job life is, inside a job's folder
SINGLE = {"quasi_static": "fatigue_nodes.csv", "modal": os.path.join("modal", "fatigue_nodes.csv"),
          "mode_acc": os.path.join("mode_acc", "fatigue_nodes.csv")}
LABEL = {"quasi_static": "quasi-static superposition", "modal": "modal stress recovery",
         "mode_acc": "mode acceleration"}


def per_node(path):
    """node -> (damage / allowed damage per repeat, row) of a fatigue_nodes.csv (the node's worst point)."""
    out = {}
    with open(path) as fh:
        for r in csv.DictReader(line for line in fh if not line.startswith("#")):
            life = float(r["life_repeats"])
            out[r["node_id"]] = (1.0 / life if life > 0 and math.isfinite(life) else 0.0, r)
    return out


def kind_result(out, kind):
    loaded = per_node(os.path.join(out, "loaded", SINGLE[kind]))
    empty = per_node(os.path.join(out, "empty", SINGLE[kind]))
    one = per_node(os.path.join(out, "round_trip", kind, "fatigue_nodes.csv"))
    summary = json.load(open(os.path.join(out, "round_trip", kind, "fatigue_summary.json")))
    trip_km = summary["sequence_m"] / 1000.0
    if set(loaded) != set(one) or set(empty) != set(one):
        raise SystemExit("job_round_trip.py: %s: the two jobs and the round trip have different nodes" % kind)
    miner = {n: loaded[n][0] + empty[n][0] for n in one}
    n_one = max(one, key=lambda n: one[n][0])
    n_miner = max(miner, key=miner.get)
    below = sum(1 for n in one if one[n][0] < miner[n] * (1 - 1e-9))

    def life(d):
        return 1.0 / d if d > 0 else math.inf

    row = one[n_one][1]
    return {
        "kind": kind,
        "trip_km": trip_km,
        "one_history": {"node": int(n_one), "damage_per_trip": one[n_one][0], "round_trips": life(one[n_one][0]),
                        "km": life(one[n_one][0]) * trip_km, "surface": row["surface"],
                        "element_set": row["element_set"], "x_m": float(row["x_m"]), "y_m": float(row["y_m"]),
                        "z_m": float(row["z_m"]), "dominant_channel": row["dominant_channel"]},
        "miner_sum": {"node": int(n_miner), "loaded": loaded[n_miner][0], "empty": empty[n_miner][0],
                      "round_trips": life(miner[n_miner]), "km": life(miner[n_miner]) * trip_km},
        # at the one history's weak spot: what the joined count adds to the two jobs' damages there
        "at_weak_spot": {"node": int(n_one), "loaded": loaded[n_one][0], "empty": empty[n_one][0],
                         "one_history": one[n_one][0],
                         "added_percent": 100.0 * (one[n_one][0] / miner[n_one] - 1) if miner[n_one] > 0 else math.inf},
        "nodes_below_miner_sum": below,
        "nodes": len(one),
    }


def main():
    out, kinds = sys.argv[1], sys.argv[2:]
    results = [kind_result(out, k) for k in kinds]
    path = os.path.join(out, "round_trip", "round_trip.json")
    tmp = path + ".tmp.%d" % os.getpid()
    with open(tmp, "w") as fh:
        json.dump({"tool": "railflex job --round-trip", "kinds": results}, fh, indent=2)
        fh.write("\n")
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)
    for r in results:
        o, m, w = r["one_history"], r["miner_sum"], r["at_weak_spot"]
        print("round trip, %s: one history %.4g round trips = %.4g km at node %d (%s, %s, %s); Miner sum of the two "
              "jobs %.4g round trips = %.4g km at node %d; at node %d the one history adds %+.1f %% to %.4g loaded + "
              "%.4g empty per trip (the load/unload cycle and the cycles across the junctions)"
              % (LABEL[r["kind"]], o["round_trips"], o["km"], o["node"], o["x_m"], o["y_m"], o["element_set"],
                 m["round_trips"], m["km"], m["node"], w["node"], w["added_percent"], w["loaded"], w["empty"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
