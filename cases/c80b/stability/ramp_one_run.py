#!/usr/bin/env python3
"""The C80B's nonlinear critical speed by one run at a slowly falling speed (docs/bogie.md 7.8, "One-run ramp").

The [frame] speed profile (docs/user-guide.md [frame]) does in one run what ramp_down.py's staircase of chained
constant-speed runs did: wheelsets 1 and 3 kicked laterally at KICK m/s at FROM km/h, held there HOLD s until
the flange-to-flange limit cycle has formed, then the speed falls at RATE (km/h)/s to TO km/h. Every element's
state (the wedges' bristles, the wheelsets' free spin) runs on through the ramp. The track is ideal and
straight all the way (a straight route of ROUTE_M m written into OUTDIR; the case's route has curves after
700 m), irregularities off.

usage: ramp_one_run.py CASE.toml OUTDIR [--from 160] [--to 100] [--rate 1.0] [--hold 15] [--kick 2.0] [--tail 0]
                       [--railflex PATH] [--set path.key=value]... [--channel PATTERN]...
(--tail S: S seconds more at the end speed; with a fast --rate that is a hold at --to, as 7.8's holds.)
writes OUTDIR/run/ (railflex run's output: channels.csv at 200 Hz, summary.json), OUTDIR/seconds.txt (per
second: time, speed, largest |y| of wheelsets 1-4 relative to their rails, wheelset 1 yaw, car body y),
OUTDIR/ramp.csv (100 Hz, plot_ramp.py's columns), and prints where the cycle leaves the flange (the last
second with wheelset 1 above FLANGE_MM, the criterion of 7.8's staircase) and where it falls below 1 mm.
"""
import argparse, csv, os, resource, subprocess, sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
FLANGE_MM = 9.5  # the LM-like stand-in's flange at 10 mm (docs/bogie.md 7.2): above 9.5 mm the wheel is on it


def straight_route(path, length_m):
    with open(path, "w") as f:
        f.write('[route]\nname = "straight"\ngauge_m = 1.435\nrail_centre_distance_m = 1.5\n\n'
                '[[segment]]\ntype = "straight"\nlength_m = %.1f\n' % length_m)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case"); ap.add_argument("outdir")
    ap.add_argument("--from", dest="v0", type=float, default=160.0); ap.add_argument("--to", dest="v1", type=float, default=100.0)
    ap.add_argument("--rate", type=float, default=1.0, help="(km/h)/s, > 0: the speed falls at this rate")
    ap.add_argument("--hold", type=float, default=15.0); ap.add_argument("--kick", type=float, default=2.0)
    ap.add_argument("--tail", type=float, default=0.0, help="s at the end speed after the ramp (a hold there)")
    ap.add_argument("--railflex", default=os.path.join(ROOT, "build/bin/railflex"))
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--channel", action="append", default=[], help="more channel patterns for run/channels.csv")
    a = ap.parse_args()
    if not (a.rate > 0 and a.v1 < a.v0):
        sys.exit("ramp_one_run.py: expected --rate > 0 and --to below --from, found %g, %g, %g" % (a.rate, a.v0, a.v1))
    os.makedirs(a.outdir, exist_ok=True)
    t_end = a.hold + (a.v0 - a.v1) / a.rate + a.tail
    # the distance to the ramp's end (the case gives distance_m): the hold, then (v0^2 - v1^2) / (2 |a|)
    v0, v1, acc = a.v0 / 3.6, a.v1 / 3.6, a.rate / 3.6
    distance_m = v0 * a.hold + (v0 * v0 - v1 * v1) / (2 * acc) + v1 * a.tail
    route_m = distance_m + 200.0  # more than the run covers
    route = os.path.abspath(os.path.join(a.outdir, "route_straight.toml"))
    straight_route(route, route_m)
    chan = ["wheelset*.pos.y", "rails*.pos.y", "wheelset1.angle.yaw", "carbody.pos.y", "frame.*"] + a.channel
    out = os.path.join(a.outdir, "run")
    cmd = [a.railflex, "run", a.case,
           "--quiet", "--out", out,
           "--set", "element.track.irregularity=none", "--set", "element.track.route_file=" + route,
           "--set", "frame.speed_kmh=%.17g" % a.v0, "--set", "frame.ramp_start_s=%.17g" % a.hold,
           "--set", "frame.accel_kmh_per_s=%.17g" % -a.rate, "--set", "frame.end_speed_kmh=%.17g" % a.v1,
           "--set", "integrator.distance_m=%.17g" % distance_m,
           "--set", "output.channels=[" + ",".join('"%s"' % c for c in chan) + "]", "--set", "output.rate_hz=200",
           "--set", "body.wheelset1.velocity_m_per_s=[0,%.17g,0]" % a.kick,
           "--set", "body.wheelset3.velocity_m_per_s=[0,%.17g,0]" % a.kick]
    for s in a.set:
        cmd += ["--set", s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("ramp_one_run.py: the run failed: %s" % r.stderr[-2000:])
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)  # the run's user + system CPU
    cpu = ru.ru_utime + ru.ru_stime
    rows = csv.reader(open(os.path.join(out, "channels.csv")))
    head = [h.split(" [")[0] for h in next(rows)]
    ix = {h: i for i, h in enumerate(head)}
    data = [[float(x) for x in row] for row in rows]
    rel = lambda row, w: 1e3 * (row[ix["wheelset%d.pos.y" % w]] - row[ix["rails%d.pos.y" % w]])
    seconds, lost, small = [], None, None
    n = int(t_end)
    for k in range(n):
        win = [row for row in data if k <= row[0] < k + 1]
        if not win:
            continue
        v_kmh = 3.6 * sum(row[ix["frame.speed"]] for row in win) / len(win)
        env = [max(abs(rel(row, w)) for row in win) for w in range(1, 5)]
        yaw = 1e3 * max(abs(row[ix["wheelset1.angle.yaw"]]) for row in win)
        cb = 1e3 * max(abs(row[ix["carbody.pos.y"]]) for row in win)
        seconds.append((k + 1, v_kmh, env, yaw, cb))
    with open(os.path.join(a.outdir, "seconds.txt"), "w") as f:
        for t, v, env, yaw, cb in seconds:
            print("t %3d s  %6.1f km/h  ws1..4 %s mm  ws1 yaw %.3f mrad  carbody %.3f mm" % (
                t, v, " ".join("%.3f" % e for e in env), yaw, cb), file=f)
        print("cpu %.1f s" % cpu, file=f)
    ramp = [s for s in seconds if s[0] > a.hold]
    if a.tail > 0:
        tail = [s for s in seconds if s[0] > t_end - a.tail]
        print("hold at %g km/h for %g s: wheelset 1 largest |y| per second %s mm" % (
            a.v1, a.tail, " ".join("%.2f" % s[2][0] for s in tail)))
    on = [s for s in ramp if s[2][0] > FLANGE_MM]
    if on:
        lost = on[-1][1]
    under = [s for s in ramp if s[2][0] < 1.0]
    if under:
        small = under[0][1]
    with open(os.path.join(a.outdir, "ramp.csv"), "w") as f:
        wr = csv.writer(f)
        wr.writerow(["t_s", "speed_kmh"] + head[1:])
        for row in data[::2]:
            wr.writerow(["%.6g" % row[0], "%.6g" % (3.6 * row[ix["frame.speed"]])] + ["%.6g" % x for x in row[1:]])
    print("one-run ramp %g -> %g km/h at %g (km/h)/s after %g s at %g km/h: cpu %.1f s" % (a.v0, a.v1, a.rate, a.hold, a.v0, cpu))
    held = [s for s in seconds if s[0] <= a.hold]
    print("limit cycle at the end of the hold: wheelset 1 %.3f mm" % (held[-1][2][0] if held else float("nan")))
    print("flange contact (wheelset 1 above %.1f mm) last at %s km/h; below 1 mm from %s km/h" % (
        FLANGE_MM, "%.1f" % lost if lost else "none", "%.1f" % small if small else "never"))


if __name__ == "__main__":
    main()
