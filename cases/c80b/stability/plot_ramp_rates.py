#!/usr/bin/env python3
"""plot_ramp_rates.py OUT.png TITLE LABEL=RAMP.csv... (ramp_one_run.py's ramp.csv; docs/bogie.md 7.8, "One-run ramp"):
wheelset 1's lateral displacement relative to its rails against the frame's speed, one panel per ramp (falling
speed from left to right), with gnuplot (pngcairo, as plot_ramp.py)."""
import csv, subprocess, sys, tempfile
png, title, runs = sys.argv[1], sys.argv[2], [a.split("=", 1) for a in sys.argv[3:]]
files = []
for label, src in runs:
    r = csv.reader(open(src)); head = [h.split(" [")[0] for h in next(r)]; ix = {h: i for i, h in enumerate(head)}
    tmp = tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False)
    for row in r:
        v = [float(x) for x in row]
        tmp.write("%.4f,%.4f\n" % (v[ix["speed_kmh"]], 1e3 * (v[ix["wheelset1.pos.y"]] - v[ix["rails1.pos.y"]])))
    tmp.close()
    files.append((label, tmp.name))
g = ["set terminal pngcairo size 1400,%d font 'DejaVu Sans,12'" % (220 * len(files) + 80), "set output '%s'" % png,
     "set datafile separator ','", "set termoption noenhanced",
     "set multiplot layout %d,1 title '%s'" % (len(files), title), "set grid", "set xrange [165:110]",
     "set yrange [-12:12]", "set ylabel 'ws1 y (mm)'", "set key top right"]
for k, (label, name) in enumerate(files):
    if k == len(files) - 1:
        g.append("set xlabel 'frame speed (km/h), falling'")
    g.append("plot '%s' u 1:2 w l lw 1 lc rgb '#1f77b4' t '%s'" % (name, label))
g.append("unset multiplot")
p = subprocess.run(["gnuplot"], input="\n".join(g) + "\n", text=True, capture_output=True)
if p.returncode: sys.exit("gnuplot failed: " + p.stderr)
