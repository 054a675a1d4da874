#!/usr/bin/env bash
# make check-all (about 35 s of CPU): the C80B's nonlinear critical speed by one run at a falling speed
# (cases/c80b/stability/ramp_one_run.py, docs/bogie.md 7.8 "One-run ramp"): ideal straight track, wheelsets 1 and 3
# kicked at 2 m/s at 160 km/h, 15 s there, then 0.5 (km/h)/s down to 110 km/h. Reference, from a second method
# (7.8's staircase of chained constant-speed runs, which has no deceleration force), on the case as shipped since
# round 7 (the bristle law at the centre plates and side bearings, docs/bogie.md 7.9): its ramp at 1 (km/h)/s held
# the flange-to-flange cycle down to 120 km/h and lost it at 119-118 km/h (a ramp reads low, by about 1 km/h at
# the switching-law case's holds). So the one-run ramp must form the flange cycle at 160 km/h (wheelset 1 beyond
# 9.9 mm, the stand-in's flange at 10 mm) and lose it between 117 km/h (1 km/h below the staircase's) and 123 km/h
# (3 km/h above, the switching-law case's fold lay 3 km/h above its staircase); measured 120.3 km/h (22 Dec 2026,
# 16:22 UTC). Faster ramps read higher, not lower: the braking inertia force through the adapter pads (docs/bogie.md
# 7.8), so the rate here is the slower one. With the switching law at the plates (main 66e6ac0) the window was
# 127-132 km/h (one run 129.3, staircase 128, holds 131 +- 1); a case whose critical speed moves needs these two
# numbers set again from the staircase or the holds.
V_LO=117 V_HI=123
. "$(dirname "$0")/script_env.sh"
out=$(python3 cases/c80b/stability/ramp_one_run.py cases/c80b/ride.toml "$tmp/ramp" --from 160 --to 110 --rate 0.5 \
  --hold 15 --railflex "$RF") || { echo "FAIL ramp_one_run.py: $out"; exit 1; }
echo "$out"
python3 - "$out" $V_LO $V_HI <<'PY'
import re, sys
text, v_lo, v_hi = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
held = float(re.search(r"end of the hold: wheelset 1 ([0-9.]+) mm", text).group(1))
m = re.search(r"last at ([0-9.]+) km/h", text)
lost = float(m.group(1)) if m else float("nan")
bad = 0
ok = held > 9.9
bad += not ok
print("%s flange-to-flange limit cycle at 160 km/h: wheelset 1 %.3f mm (> 9.9 mm)" % ("ok  " if ok else "FAIL", held))
ok = v_lo <= lost <= v_hi
bad += not ok
print("%s flange contact lost at %.1f km/h, within [%g, %g] km/h (staircase ramp 119-118 km/h, bristle law at the plates)" % (
    "ok  " if ok else "FAIL", lost, v_lo, v_hi))
sys.exit(1 if bad else 0)
PY
