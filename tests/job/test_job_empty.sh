#!/usr/bin/env bash
# The empty C80B (cases/c80b/ride_empty.toml, make_ride.py --load empty; docs/job.md "The empty car"): the generator
# writes both load states as committed (ride.toml unchanged by the load state); on ideal track the tare car starts at
# rest in the equilibrium make_ride.py computed (wheel loads = the tare car's weight / 8, each side bearing the preload
# its installed height gives under the tare, centre plates and side bearings carry half the tare body), checked
# against the loaded car's own statics from the same run of the same elements; 60 m of the empty job
# (`--set job.load_state=empty` on ride.toml: the empty twin, flexible body, FE fatigue without cargo loads) with
# irregularities runs through without derailment; bad load states are refused.
. "$(dirname "$0")/../support/script_env.sh"
export OPENBLAS_NUM_THREADS=1
c80b="$root/cases/c80b"

# 1. the generator: both committed case files are what make_ride.py writes (the load state adds ride_empty.toml
#    and leaves ride.toml byte for byte)
python3 "$c80b/make_ride.py" "$work/ride.toml" && python3 "$c80b/make_ride.py" --load empty "$work/ride_empty.toml" ||
  { echo "FAIL make_ride.py"; exit 1; }
for f in ride.toml ride_empty.toml; do
  if cmp -s "$work/$f" "$c80b/$f"; then echo "ok   make_ride.py writes cases/c80b/$f as committed"
  else echo "FAIL make_ride.py's $f differs from cases/c80b/$f (rerun make_ride.py)"; failures=$((failures + 1)); fi
done

# 2. statics on ideal track, 40 m at 100 km/h, rigid car body (railflex run: the case's [[body]] carbody), empty and
#    loaded in the same way
for st in empty loaded; do
  f="$c80b/ride_$st.toml" && [ $st = loaded ] && f="$c80b/ride.toml"
  "$railflex" run "$f" --set integrator.distance_m=40 --set element.track.irregularity=none --out "$work/ideal_$st" --quiet ||
    { echo "FAIL railflex run $f on ideal track"; exit 1; }
done
python3 - "$c80b/ride_empty.toml" "$work/ideal_empty/channels.csv" "$c80b/ride.toml" "$work/ideal_loaded/channels.csv" <<'EOF'
import csv, sys, tomllib
fails = 0
def check(what, measured, reference, tol, why, absolute=False):
    global fails
    err = abs(measured - reference) if absolute else abs(measured - reference) / abs(reference)
    ok = err <= tol
    print("%s %s: %.9g, reference %.9g (%s %.1e), tolerance %.0e %s (%s)" % ("ok  " if ok else "FAIL", what, measured,
          reference, "abs." if absolute else "rel.", err, tol, "absolute" if absolute else "relative", why))
    fails += not ok
def load(case_path, csv_path):
    case = tomllib.load(open(case_path, "rb"))
    rows = list(csv.reader(open(csv_path)))
    names = [h.split(" [")[0] for h in rows[0]]
    data = [[float(x) for x in r] for r in rows[1:]]
    return case, names, data
def mean(names, data, name):   # over the last quarter (after 0.8 s)
    i, q = names.index(name), data[3 * len(data) // 4:]
    return sum(r[i] for r in q) / len(q)
case, names, data = load(sys.argv[1], sys.argv[2])
lcase, lnames, ldata = load(sys.argv[3], sys.argv[4])
g = case["case"]["gravity_m_per_s2"]
mass = {b["name"]: b["mass_kg"] for b in case["body"]}
el = {e["name"]: e for e in case["element"]}
lel = {e["name"]: e for e in lcase["element"]}
check("no cargo body and no cargo link in the empty case", float("cargo" in mass or "cargo_link" in el), 0.0, 0,
      "the tare car alone", absolute=True)
tare_kg = sum(m for n, m in mass.items() if not n.startswith("rails"))   # the vehicle; the rails stand on the ballast
print("ok   the tare car: %.0f kg (car body %.0f kg and the bogie parts)" % (tare_kg, mass["carbody"]))
check("tare car mass under the C80 family's 20 t and above 18 t", tare_kg, 19000.0, 1000.0,
      "REFERENCES.md 1: C80 tare under 20 t (our 11 380 kg FE body and Zhai's bogie parts)", absolute=True)
wheels = ["ws%d_contact.%s.vertical_force" % (w, s) for w in range(1, 5) for s in ("left", "right")]
check("sum of the 8 wheel vertical forces = the tare car's weight", sum(mean(names, data, w) for w in wheels),
      tare_kg * g, 1e-6, "statics: only the decayed settling and the integrator's error remain")
for w in wheels:
    check("static wheel load %s = tare weight / 8" % w.split(".vertical")[0].replace("_contact", ""), mean(names, data, w),
          tare_kg * g / 8, 1e-6, "statics and the car's symmetry in x and y (the tare body's centre of mass midway "
          "between the bogies); measured 6e-13")
body = mass["carbody"] * g
for b in (1, 2):
    carried = sum(mean(names, data, n) for n in ("cp%d.force.z" % b, "sb%dL.force.z" % b, "sb%dR.force.z" % b))
    check("centre plate %d + its side bearings = half the tare body's weight" % b, carried, body / 2, 1e-6,
          "the body's own equilibrium and the car's symmetry")
check("front centre plate = rear centre plate", mean(names, data, "cp1.force.z"), mean(names, data, "cp2.force.z"), 1e-6,
      "symmetry")
# the side bearings' installed height: the same element as the loaded car's; with the lighter body on the centre
# plate, the plate's face springs back by (P_cp,loaded - P_cp,empty) / k_cp, the bearing extends by as much and loses
# k_sb times it. Both sides from the two runs' own channels; element stiffnesses from the two case files.
k_cp, k_sb = el["cp1"]["k_z_N_per_m"], el["sb1L"]["k_z_N_per_m"]
check("the same centre plate and side bearing as the loaded car's", float(k_cp != lel["cp1"]["k_z_N_per_m"] or
      k_sb != lel["sb1L"]["k_z_N_per_m"]), 0.0, 0, "one car, two load states", absolute=True)
for sb in ("sb1L", "sb1R", "sb2L", "sb2R"):
    cp = "cp" + sb[2]
    ref = mean(lnames, ldata, sb + ".force.z") - k_sb * (mean(lnames, ldata, cp + ".force.z") - mean(names, data, cp + ".force.z")) / k_cp
    check("side bearing %s under the tare = the loaded bearing's force less k_sb x the centre plate's spring-back" % sb,
          mean(names, data, sb + ".force.z"), ref, 1e-6, "linear face and column: exact but for the settling; measured 1.2e-9")
iz = names.index("carbody.pos.z")
z = [r[iz] for r in data]
check("the car starts at rest: car body height over the 40 m less its start height", max(abs(v - z[0]) for v in z), 0.0,
      1e-6, "1 um: the start is the computed equilibrium (the empty wheels' measured approach, make_ride.py); the wheels "
      "starting 0.2 mm in the air (Hertz's N^(2/3) scaling of the loaded approach) moved the body 0.26 mm; after a change "
      "of the wheel load or the profiles, measure EMPTY_APPROACH_M again as make_ride.py says", absolute=True)
sys.exit(1 if fails else 0)
EOF
[ $? -eq 0 ] || failures=$((failures + 1))

# 3. the empty job: the loaded case's empty twin, its default (flexible) body, 60 m with the class 5 excitation
out="$work/job"
"$railflex" job "$c80b/ride.toml" --set job.load_state=empty --set integrator.distance_m=60 --fe-cache "$work/fe-cache" \
  --out "$out" --quiet >"$work/job.txt" 2>&1 || { echo "FAIL railflex job --set job.load_state=empty: $(tail -5 "$work/job.txt")"; exit 1; }
python3 - "$out" <<'EOF'
import csv, json, sys
out = sys.argv[1]
fails = 0
def check(what, ok, detail):
    global fails
    print("%s %s: %s" % ("ok  " if ok else "FAIL", what, detail))
    fails += not ok
s = json.load(open(out + "/summary.json"))
d = s["speed_m_per_s"] * s["integrator"]["t_end_s"]
check("the empty twin ran to the end of its 60 m", s["case_id"] == "c80b_ride_empty" and s["completed"] and abs(d - 60) < 1e-6,
      "case %s, completed %s, %.3f m" % (s["case_id"], s["completed"], d))
check("the flexible car body (the case's [job] default)", '"body": "carbody"' in open(out + "/summary.json").read(),
      "summary.json names the plugin body carbody")
lm = open(out + "/body/loadmap.toml").read()
check("the fatigue load map has no cargo loads (c80b_loadmap_empty.toml)", 'channel = "cargo' not in lm and lm.count("[[load]]") == 10,
      "%d loads: centre plates x/y/z and side bearings z" % lm.count("[[load]]"))
rows = list(csv.reader(open(out + "/channels.csv")))
names = [h.split(" [")[0] for h in rows[0]]
wheels = [i for i, n in enumerate(names) if n.endswith("vertical_force") and n.startswith("ws")]
low = min(float(r[i]) for r in rows[1:] for i in wheels)
check("no wheel lifts off (smallest wheel load > 1 kN, the ride consumer's total-unloading threshold)", low > 1e3,
      "smallest of the 8 wheels' loads %.0f N against 23.3 kN static" % low)
saf = json.load(open(out + "/safety.json"))["summary"]
yq = saf["y_over_q"]["max"]
check("no flange climbing: Y/Q held over 0.05 s below GB 5599-85's allowed 1.2", 0 < yq < 1.2, "Y/Q %.3f" % yq)
import os
for f in ("fatigue_nodes.csv", "mode_acc/fatigue_nodes.csv", "modal/fatigue_nodes.csv", "life.png"):
    check("result %s" % f, os.path.getsize(os.path.join(out, f)) > 0, "present, not empty")
sys.exit(1 if fails else 0)
EOF
[ $? -eq 0 ] || failures=$((failures + 1))

# 4. bad load states: refused before anything runs
expect "an unknown load state (the case loader)" 2 "load_state" -- "$railflex" run "$c80b/ride.toml" --set job.load_state=emty --out "$work/bad1"
expect "an unknown load state (the job)" 2 "expected \"loaded\" or \"empty\", found 'emty'" -- "$railflex" job "$c80b/ride.toml" --set job.load_state=emty --out "$work/bad2"
expect "the loaded state on the empty case" 2 "the case is the empty car" -- "$railflex" job "$c80b/ride_empty.toml" --set job.load_state=loaded --out "$work/bad3"
expect "the empty car with the beam-theory body (its load map has the cargo)" 2 "takes the FE stress source" -- \
  "$railflex" job "$c80b/ride_empty.toml" --stress-source beam --out "$work/bad4"
expect "an empty twin that is not there" 2 "no empty twin" -- "$railflex" job "$c80b/cargo_granular.toml" --set job.load_state=empty --out "$work/bad5"
for b in bad2 bad3 bad4 bad5; do
  [ -e "$work/$b" ] && { echo "FAIL a refused job left a results folder $b"; failures=$((failures + 1)); }
done
# 5. the rigid empty car over 150 m of the irregular track with every channel (round 7, docs/job.md: before the
#    bristle law's fix this run stopped at 84 m: the rear wedges' bound fell to 336 N as their control springs
#    unloaded, and the old law's sliding term pushed the friction 21 kN past it): it runs to the end, and every
#    wedge's friction stays within its bound plus the bristle damping's share, at most c |v| (c = 2e4 N s/m, the
#    wedge's sliding speed below 0.1 m/s here: 2 kN), every side bearing's within mu f_z + 1 kN (c = 1e4 N s/m)
"$railflex" run "$c80b/ride_empty.toml" --set integrator.distance_m=150 --set 'output.channels=["*"]' \
  --out "$work/lift" --quiet || { echo "FAIL the rigid empty car did not run its 150 m"; failures=$((failures + 1)); }
[ -f "$work/lift/channels.csv" ] && python3 - "$c80b/ride_empty.toml" "$work/lift/channels.csv" <<'EOF'
import csv, math, sys, tomllib
case = tomllib.load(open(sys.argv[1], "rb"))
bearings = {e["name"]: e["mu"] for e in case["element"] if e.get("type") == "suspension.side_bearing"}
wedges = [e["name"] for e in case["element"] if e.get("type") == "suspension.friction_wedge"]
rows = csv.reader(open(sys.argv[2]))
head = [h.split(" [")[0] for h in next(rows)]
col = {n: i for i, n in enumerate(head)}
worst = {"wedge": (-math.inf, ""), "bearing": (-math.inf, "")}
for r in rows:
    v = lambda name: float(r[col[name]])
    for w in wedges:
        ex = math.hypot(v(w + ".friction.y"), v(w + ".friction.z")) - v(w + ".friction_bound")
        if ex > worst["wedge"][0]: worst["wedge"] = (ex, "%s at %s s" % (w, r[0]))
    for b, mu in bearings.items():
        ex = math.hypot(v(b + ".force.x"), v(b + ".force.y")) - mu * max(v(b + ".force.z"), 0.0)
        if ex > worst["bearing"][0]: worst["bearing"] = (ex, "%s at %s s" % (b, r[0]))
fails = 0
for kind, n, tol in (("wedge", len(wedges), 2e3), ("bearing", len(bearings), 1e3)):
    ok = n > 0 and worst[kind][0] <= tol
    fails += not ok
    print("%s %d %ss' friction within its bound + %g N over 150 m: largest excess %.1f N (%s)"
          % ("ok  " if ok else "FAIL", n, kind, tol, worst[kind][0], worst[kind][1]))
sys.exit(1 if fails else 0)
EOF
[ $? -eq 0 ] || failures=$((failures + 1))

[ $failures -eq 0 ] && echo "all passed" || echo "$failures failed"
exit $((failures > 0))
