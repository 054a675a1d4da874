#!/usr/bin/env bash
# make check-all (about 35 s of CPU): the C80B's nonlinear critical speed by one run at a falling speed
# (cases/c80b/stability/ramp_one_run.py, docs/bogie.md 7.8 "One-run ramp"): ideal straight track, wheelsets 1 and 3
# kicked at 2 m/s at 160 km/h, 15 s there, then 0.5 (km/h)/s down to 120 km/h. References, from a second method
# (7.8's staircase of chained constant-speed runs, which has no deceleration force): its ramp at 0.5 (km/h)/s held
# the flange contact to 128 km/h, and its holds put the fold at V_nl = 131 +- 1 km/h, which a ramp passes before
# the cycle has collapsed (a ramp reads low). So the one-run ramp must form the flange cycle at 160 km/h (wheelset 1
# beyond 9.9 mm, the stand-in's flange at 10 mm) and lose it between 127 km/h (1 km/h below the staircase's) and
# 132 km/h (the fold's upper bound); measured 129.3 km/h (22 Dec 2026). Faster ramps read higher, not lower: the
# braking inertia force through the adapter pads (docs/bogie.md 7.8), so the rate here is the slower one.
# The window belongs to the case as it was at main 66e6ac0 (switching-speed law at the centre plates and side
# bearings); a case whose critical speed moves (the bristle law there, main a3c4d5b: about 120 km/h) needs the
# staircase's or the holds' figures of docs/bogie.md measured again and these two numbers set from them.
V_LO=127 V_HI=132
. "$(dirname "$0")/script_env.sh"
out=$(python3 cases/c80b/stability/ramp_one_run.py cases/c80b/ride.toml "$tmp/ramp" --from 160 --to 120 --rate 0.5 \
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
print("%s flange contact lost at %.1f km/h, within [%g, %g] km/h (staircase ramp 128, V_nl 131 +- 1)" % (
    "ok  " if ok else "FAIL", lost, v_lo, v_hi))
sys.exit(1 if bad else 0)
PY
