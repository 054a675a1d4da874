#!/usr/bin/env bash
# A free-rolling wheelset under a speed ramp (docs/contact.md 2.15): cases/ramp_spin.toml, the C80B's axle load on
# rigid ideal straight track, holds 30 m/s, slows at 1 m/s^2 to 28 m/s, holds again; and the same accelerating
# from 28 to 30 m/s. The spin is free (spin_inertia_kg_m2 J = 100: spin_rate about V/r_c is a state with
# J (a/r_c + spin_rate') = axle torque), so the rails must take the spin down (up): the change of the wheels'
# summed longitudinal creep force from the hold to the ramp is -J a / r^2 per wheelset (d(Omega)/dt = a/r,
# J a/r = -r sum Fx), r the centred wheelset's rolling radius (its channel). Tolerance 0.5 %: the creepage
# moves by 1.5e-5 on a non-linear creep law with the spin creepage of the S1002/UIC60 contact (measured 0.04 %).
# (At constant speed the free spin settles where the axle torque of all contact forces vanishes, -13.7 N
# summed; that offset is the hold's and is taken off.) With the spin held (J = 0: the prescribed spin V(t)/r_c)
# the ramp needs no torque from the rails: sum Fx unchanged, 1e-3 of J a/r^2. Nothing else may move: normal
# forces 1e-4 relative, lateral forces 1e-3 relative, neither changes sign, the wheelset's lateral
# displacement below 1 nm; sum Fx steps at the ramp's ends only, without overshoot (1e-3 of the step); all
# from 0.1 s on, after the wheelset has settled on the rails.
. "$(dirname "$0")/script_env.sh"
Q=$C/ramp_spin.toml
"$RF" run $Q --quiet --out "$tmp/down" || { echo "FAIL run slowing"; exit 1; }
"$RF" run $Q --quiet --out "$tmp/up" --set frame.speed_m_per_s=28 --set frame.accel_m_per_s2=1 \
  --set frame.end_speed_m_per_s=30 || { echo "FAIL run accelerating"; exit 1; }
"$RF" run $Q --quiet --out "$tmp/held" --set element.contact.spin_inertia_kg_m2=0 || { echo "FAIL run held spin"; exit 1; }
python3 - "$tmp" <<'PY' || exit 1
import csv, sys
tmp = sys.argv[1]
J, t0, t1, t2 = 100.0, 0.1, 0.3, 2.3  # t0: the wheelset has settled on the rails (from 0.07 mm off)
def load(path):
    with open(path) as f:
        r = csv.reader(f)
        h = [x.split(' [')[0] for x in next(r)]
        rows = [list(map(float, x)) for x in r]
    return {n: [row[i] for row in rows] for i, n in enumerate(h)}
bad = 0
def check(what, ok, text):
    global bad
    bad += not ok
    print("%s %-72s %s" % ("ok  " if ok else "FAIL", what, text))
def window(ch, lo, hi):
    return [ch["sum_fx"][i] for i, t in enumerate(ch["t_s"]) if lo <= t <= hi]
for name, a in (("down", -1.0), ("up", 1.0), ("held", -1.0)):
    ch = load("%s/%s/channels.csv" % (tmp, name))
    ch["sum_fx"] = [l + r for l, r in zip(ch["contact.left.longitudinal_force"], ch["contact.right.longitudinal_force"])]
    i0 = next(i for i, t in enumerate(ch["t_s"]) if t >= t0)  # after the vertical start transient
    r = ch["contact.left.rolling_radius"][i0]
    ref = -J * a / r ** 2
    hold = sum(window(ch, 0.1, t1)) / len(window(ch, 0.1, t1))
    ramp = window(ch, t1 + 0.02, t2)  # the spin state settles within 2 ms (J V / (r^2 f11))
    after = window(ch, t2 + 0.02, 3.0)
    if name != "held":
        d = sum(ramp) / len(ramp) - hold
        check("%s: ramp less hold of sum Fx vs -J a / r^2 = %.3f N (r %.6f m)" % (name, ref, r),
              abs(d - ref) <= 5e-3 * abs(ref), "measured %.3f N, error %.3f %% (tol 0.5 %%)" % (d, 100 * (d - ref) / ref))
        spread = max(ramp) - min(ramp)
        check("%s: sum Fx steady through the ramp" % name, spread <= 1e-3 * abs(ref), "spread %.3g N" % spread)
        check("%s: back to the hold's value after the ramp" % name, abs(sum(after) / len(after) - hold) <= 1e-3 * abs(ref),
              "after %.4f N, hold %.4f N" % (sum(after) / len(after), hold))
        steps = [(abs(y - x), t) for x, y, t in zip(ch["sum_fx"], ch["sum_fx"][1:], ch["t_s"][1:]) if t > t0]
        big = ["%.3f" % t for s, t in steps if s > 1e-3 * abs(ref)]
        lo, hi = min(ch["sum_fx"][i0:]), max(ch["sum_fx"][i0:])
        check("%s: sum Fx steps only at the ramp's ends (within 5 ms), no overshoot" % name,
              all(abs(float(t) - t1) < 0.005 or abs(float(t) - t2) < 0.005 for t in big) and
              hi - lo <= 1.001 * abs(ref), "steps above 1e-3 of it at t = %s s; range %.3f N" % (" ".join(big), hi - lo))
    else:
        d = max(abs(x - hold) for x in ramp + after)
        check("held spin (J = 0): sum Fx unchanged by the ramp (the spin is prescribed)", d <= 1e-3 * abs(ref),
              "largest change %.3g N (tol %.3g N)" % (d, 1e-3 * abs(ref)))
    for side in ("left", "right"):
        for q, tol in (("normal_force", 1e-4), ("lateral_force", 1e-3)):
            x = ch["contact.%s.%s" % (side, q)]
            x0 = x[len(window(ch, 0, t1)) - 1]
            dev = max(abs(v - x0) for v in x[i0:]) / abs(x0)
            check("%s: %s %s steady and of one sign" % (name, side, q), dev <= tol and all(v * x0 > 0 for v in x[i0:]),
                  "largest change %.3g of %.6g N (tol %g)" % (dev, x0, tol))
    y = max(abs(v) for v in ch["ws.pos.y"][i0:])
    check("%s: wheelset stays centred" % name, y < 1e-9, "largest |y| %.3g m" % y)
sys.exit(1 if bad else 0)
PY
