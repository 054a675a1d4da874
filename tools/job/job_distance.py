#!/usr/bin/env python3
"""Prints the distance (m) a railflex case will cover, from its [integrator] distance_m or t_end_s and its
[frame] speed (or speed ramp), after the --set values given (path.key=value) -- the route sample the fatigue load map
needs before the run starts. Usage: job_distance.py CASE.toml [path.key=value]..."""
import sys
import tomllib


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], "rb") as f:
        case = tomllib.load(f)
    integ, frame = dict(case.get("integrator", {})), dict(case.get("frame", {}))
    for kv in sys.argv[2:]:
        key, _, value = kv.partition("=")
        table, _, name = key.partition(".")
        if table == "integrator" and name in ("distance_m", "t_end_s"):
            integ.pop("distance_m", None)
            integ.pop("t_end_s", None)
            integ[name] = float(value)
        for pair in (("speed_kmh", "speed_m_per_s"), ("accel_kmh_per_s", "accel_m_per_s2"),
                     ("end_speed_kmh", "end_speed_m_per_s"), ("ramp_start_s",)):
            if table == "frame" and name in pair:
                for k in pair:
                    frame.pop(k, None)
                frame[name] = float(value)
    si = lambda si_key, kmh_key, dflt: frame[si_key] if si_key in frame else (frame[kmh_key] / 3.6 if kmh_key in frame else dflt)
    speed = si("speed_m_per_s", "speed_kmh", 0.0)
    if "distance_m" in integ:
        distance = float(integ["distance_m"])
    elif "t_end_s" in integ:
        t = float(integ["t_end_s"])
        a = si("accel_m_per_s2", "accel_kmh_per_s", 0.0)
        if a == 0:
            distance = t * speed
        else:  # the [frame] ramp's s(t) - s0 (docs/theory.md, "Frame speed profile"; the solver checks the keys)
            t1 = float(frame.get("ramp_start_s", 0.0))
            v1 = si("end_speed_m_per_s", "end_speed_kmh", speed)
            t2 = t1 + (v1 - speed) / a
            tau = min(max(t - t1, 0.0), t2 - t1)
            distance = speed * min(t, t1) + speed * tau + 0.5 * a * tau * tau + v1 * max(t - t2, 0.0)
    else:
        print("job_distance.py: %s has neither integrator.distance_m nor t_end_s" % sys.argv[1], file=sys.stderr)
        return 1
    print("%.3f" % distance)
    return 0


if __name__ == "__main__":
    sys.exit(main())
