#!/usr/bin/env bash
# `railflex job --round-trip` (docs/job.md, "A round trip: loaded one way, empty back"): the loaded job and its
# empty twin with the same options (here the rigid car body, 40 m with the class 5 excitation, the coarse 0.3 m FE
# body, its cache in the test's folder), then the quasi-static life of the two runs counted as one stress history:
#  - the round trip's life files are `railflex fatigue` on the two records by hand (identical files);
#  - round_trip.json: round trips x 2 x 40 m = km (1e-9), the Miner-sum figure = the recipe of docs/job.md recomputed
#    here from the two jobs' fatigue_nodes.csv (1e-9), and at every node the one history is not below either job
#    alone (a property of rainflow counting, tests/fatigue/test_sequence.c; 1e-8 for the files' 9 digits);
#  - the empty case, the granular twin and a body of one's own refused with --round-trip (exit 2, no folder).
. "$(dirname "$0")/../support/script_env.sh"
export OPENBLAS_NUM_THREADS=1
c80b="$root/cases/c80b"
out="$work/trip"
"$railflex" job "$c80b/ride.toml" --round-trip --body-model rigid --fe-mesh-m 0.3 --fe-cache "$work/fe-cache" \
  --set integrator.distance_m=40 --out "$out" >"$work/job.txt" 2>&1 ||
  { echo "FAIL railflex job --round-trip: $(tail -5 "$work/job.txt")"; exit 1; }
grep "round trip, quasi-static" "$work/job.txt" | sed 's/^/     /'
L="$out/loaded" E="$out/empty"
"$railflex" fatigue --stresses "$L/body/stresses.csv" --loadmap "$L/body/loadmap.toml" --log "$L/run.lcmlog" \
  --stresses "$E/body/stresses.csv" --loadmap "$E/body/loadmap.toml" --log "$E/run.lcmlog" --out "$work/by_hand" >/dev/null ||
  { echo "FAIL railflex fatigue on the two records by hand"; failures=$((failures + 1)); }
for f in fatigue_nodes.csv fatigue_hotspots.csv; do
  cmp -s "$out/round_trip/quasi_static/$f" "$work/by_hand/$f" && echo "ok   round_trip/quasi_static/$f = railflex fatigue on the two records" \
    || { echo "FAIL round_trip/quasi_static/$f differs from railflex fatigue on the two records"; failures=$((failures + 1)); }
done
python3 - "$out" <<'EOF'
import csv, json, sys
out = sys.argv[1]
fails = 0
def check(what, ok, detail):
    global fails
    print("%s %s: %s" % ("ok  " if ok else "FAIL", what, detail))
    fails += not ok
def nodes(p):
    return {r["node_id"]: r for r in csv.DictReader(l for l in open(p) if l[0] != "#")}
s = json.load(open(out + "/summary.json".replace("/summary", "/loaded/summary")))
check("the loaded job is the loaded case", s["case_id"] == "c80b_ride", s["case_id"])
s = json.load(open(out + "/empty/summary.json"))
check("the empty job is the empty twin", s["case_id"] == "c80b_ride_empty", s["case_id"])
k = json.load(open(out + "/round_trip/round_trip.json"))["kinds"]
check("a rigid car body: the quasi-static life only", [x["kind"] for x in k] == ["quasi_static"], str([x["kind"] for x in k]))
r = k[0]
o, m = r["one_history"], r["miner_sum"]
check("one history: km = round trips x 0.08 km", abs(o["km"] - 0.08 * o["round_trips"]) <= 1e-9 * o["km"],
      "%.6g round trips, %.6g km" % (o["round_trips"], o["km"]))
# the recipe of docs/job.md, from the two jobs' own files
loaded, empty = nodes(out + "/loaded/fatigue_nodes.csv"), nodes(out + "/empty/fatigue_nodes.csv")
frac = lambda r: 1 / float(r["life_repeats"])
trip = {n: frac(loaded[n]) + frac(empty[n]) for n in loaded}
n = max(trip, key=trip.get)
check("the Miner-sum figure = docs/job.md's recipe", int(n) == m["node"] and abs(1 / trip[n] - m["round_trips"]) <= 1e-9 / trip[n],
      "node %s, %.6g round trips (json: node %d, %.6g)" % (n, 1 / trip[n], m["node"], m["round_trips"]))
one = nodes(out + "/round_trip/quasi_static/fatigue_nodes.csv")
worst = max((max(frac(loaded[n]), frac(empty[n])) / float(one[n]["damage"]) - 1, n) for n in one if float(one[n]["damage"]) > 0)
check("every node: one history >= either job alone (1e-8)", worst[0] <= 1e-8, "largest shortfall %.3g at node %s" % worst)
w = r["at_weak_spot"]
print("     weak spot node %d: %.4g loaded + %.4g empty per trip, one history %.4g (%+.1f %%)" % (
    w["node"], w["loaded"], w["empty"], w["one_history"], w["added_percent"]))
sys.exit(1 if fails else 0)
EOF
[ $? -eq 0 ] || failures=$((failures + 1))
[ ! -e "$out/INCOMPLETE.job" ] && echo "ok   no INCOMPLETE.job left" || { echo "FAIL INCOMPLETE.job left"; failures=$((failures + 1)); }

expect "--round-trip on the empty case" 2 "--round-trip: expected the loaded case" -- \
  "$railflex" job "$c80b/ride_empty.toml" --round-trip --out "$work/bad1"
expect "--round-trip on the granular twin" 2 "cargo.model=granular (no empty twin)" -- \
  "$railflex" job "$c80b/ride.toml" --round-trip --set cargo.model=granular --out "$work/bad2"
expect "--round-trip with a body of one's own" 2 "--stresses/--loadmap/--mesh" -- \
  "$railflex" job "$c80b/ride.toml" --round-trip --stresses a.csv --loadmap b.toml --mesh c.bdf --out "$work/bad3"
for b in bad1 bad2 bad3; do
  [ -e "$work/$b" ] && { echo "FAIL a refused job left a results folder $b"; failures=$((failures + 1)); }
done
[ $failures -eq 0 ] && echo "all passed" || echo "$failures failed"
exit $((failures > 0))
