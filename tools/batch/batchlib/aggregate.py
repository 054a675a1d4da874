"""Aggregation of a sweep: the sweep table (one row per point: its values, state and figures; CSV and
JSON), the spread of every figure across irregularity seeds (min, mean, max, standard deviation; life as a
distribution), and the paper's plots made with gnuplot (docs/batch.md). Everything is computed from the
case folders alone, so the local pool and Slurm give the same table."""
import csv
import io
import math
import os
import shutil
import statistics

from . import atomic, casework, gnuplot

FIGURES = [  # (column, ride.json axis, key)
    ("v_acc_max_m_per_s2", "vertical", "max_abs_m_per_s2"),
    ("l_acc_max_m_per_s2", "lateral", "max_abs_m_per_s2"),
    ("v_dynamic_load_coefficient", "vertical", "dynamic_load_coefficient"),
    ("l_dynamic_load_coefficient", "lateral", "dynamic_load_coefficient"),
    ("v_sperling", "vertical", "sperling"),
    ("l_sperling", "lateral", "sperling"),
]
SAFETY = ["y_over_q_max", "unloading_max", "lateral_force_max_N", "life_km"]


def _sperling(axis):
    return max(axis["sperling_record"], axis["sperling_window_max"])


def figures(d):
    """The figures of one complete case folder: the maxima over its sensors and wheels."""
    ride = atomic.read_json(os.path.join(d, "ride.json")) or {}
    row = {}
    for col, axis, key in FIGURES:
        vals = [(_sperling(s[axis]) if key == "sperling" else s[axis][key]) for s in ride.get("sensors", [])]
        row[col] = max(vals) if vals else None
    wheels, wsets = ride.get("wheels", []), ride.get("wheelsets", [])
    row["y_over_q_max"] = max((w["y_over_q_held"] for w in wheels), default=None)
    row["unloading_max"] = max((w["unloading_held"] for w in wheels), default=None)
    row["lateral_force_max_N"] = max((w["lateral_force_held_N"] for w in wsets), default=None)
    fat = atomic.read_json(os.path.join(d, "fatigue_summary.json")) or {}
    row["life_km"] = (fat.get("worst") or {}).get("life_km")
    return row


def table(out, sweep):
    keys = list(sweep["matrix_keys"])
    for p in sweep["points"]:
        for k in p["values"]:
            if k not in keys:
                keys.append(k)
    rows = []
    for p in sweep["points"]:
        st, detail = casework.state(out, sweep, p)
        row = {"id": p["id"], "state": st}
        row.update({k: p["values"].get(k) for k in keys})
        row.update(figures(casework.case_dir(out, p)) if st == "done" else
                   {c: None for c in [f[0] for f in FIGURES] + SAFETY})
        row["reason"] = detail.get("reason", "") if st in ("failed", "stale") and detail else ""
        rows.append(row)
    return keys, rows


def spread(sweep, keys, rows):
    """Groups the complete rows by every matrix key but the seed keys; per figure n, min, mean, max, std."""
    group_keys = [k for k in keys if k not in sweep["seed_keys"]]
    groups = {}
    for r in rows:
        if r["state"] == "done":
            groups.setdefault(tuple(repr(r[k]) for k in group_keys), []).append(r)
    out = []
    for _, members in groups.items():
        g = {k: members[0][k] for k in group_keys}
        g["n"] = len(members)
        for col in [f[0] for f in FIGURES] + SAFETY:
            vals = [m[col] for m in members if m[col] is not None]
            if not vals:
                continue
            g[col + "_min"], g[col + "_max"] = min(vals), max(vals)
            g[col + "_mean"] = statistics.fmean(vals)
            g[col + "_std"] = statistics.stdev(vals) if len(vals) > 1 else 0.0
            if col == "life_km":  # life as a distribution: its values, and the median
                g["life_km_values"] = sorted(vals)
                g["life_km_median"] = statistics.median(vals)
        out.append(g)
    return group_keys, out


def _csv(rows, columns):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow(["" if r.get(c) is None else (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in columns])
    return buf.getvalue()


GRADE_BANDS = [(0, 3.5, "#d9f0d3", "grade 1"), (3.5, 4.0, "#fff7bc", "grade 2"), (4.0, 4.25, "#fdd0a2", "grade 3"),
               (4.25, 6.0, "#fcbba1", "not acceptable")]


def _gnuplot_script(png, title, xlabel, ylabel, series, bands=False, logy=False, ymax=None):
    lines = ["set terminal pngcairo noenhanced size 900,540 font 'DejaVu Sans,11'", "set output '%s'" % png,
             "set title '%s'" % title, "set xlabel '%s'" % xlabel, "set ylabel '%s'" % ylabel,
             "set grid", "set key below", "set datafile missing '?'", "set offsets graph 0.03, graph 0.03, graph 0.1, graph 0.1"]
    if logy:
        lines.append("set logscale y")
    if bands:  # GB 5599-85 freight grades (docs/ride.md, unconfirmed bands)
        lines.append("set offsets graph 0.03, graph 0.03, 0, 0")
        lines.append("set yrange [0:%g]" % max(4.6, 1.1 * (ymax or 0)))
        for i, (lo, hi, color, label) in enumerate(GRADE_BANDS):
            lines.append("set object %d rect from graph 0, first %g to graph 1, first %g behind fc rgb '%s' "
                         "fs solid 1.0 noborder" % (i + 1, lo, hi, color))
            lines.append("set label %d '%s' at graph 0.01, first %g front font ',9'" % (i + 1, label, (lo + hi) / 2 if hi < 6 else lo + 0.15))
    lines.append("plot " + ", ".join(series))
    return "\n".join(lines) + "\n"


def plots(out_dir, sweep, keys, rows, group_keys, groups, batch=None):
    """PNG plots of every figure against the sweep's x key. Returns the list of files made. batch: a
    gnuplot.Batch that draws them later with the other plots (None: drawn here)."""
    x = sweep["x"]
    if x is None or shutil.which("gnuplot") is None:
        return []
    os.makedirs(out_dir, exist_ok=True)
    done = sorted([r for r in rows if r["state"] == "done" and isinstance(r.get(x), (int, float))], key=lambda r: r[x])
    if not done:
        return []
    cols = [f[0] for f in FIGURES] + SAFETY
    with open(os.path.join(out_dir, "points.dat"), "w") as f:
        f.write("# " + " ".join([x] + cols) + "\n")
        for r in done:
            f.write(repr(float(r[x])))
            for c in cols:
                f.write(" " + ("?" if r[c] is None else repr(float(r[c]))))
            f.write("\n")
    multi = any(g["n"] > 1 for g in groups)
    gs = sorted([g for g in groups if isinstance(g.get(x), (int, float))], key=lambda g: g[x])
    with open(os.path.join(out_dir, "spread.dat"), "w") as f:
        f.write("# x then mean min max per column\n")
        for g in gs:
            f.write(repr(float(g[x])))
            for c in cols:
                f.write("".join(" " + (repr(float(g[c + s])) if c + s in g else "?") for s in ("_mean", "_min", "_max")))
            f.write("\n")
    made = []
    own = gnuplot.Batch()
    xl = x

    def col(c):
        return cols.index(c) + 2

    def scol(c):
        return 2 + 3 * cols.index(c)

    def series_for(c, label, color):
        s = []
        if multi:
            s.append("'spread.dat' using 1:%d:%d:%d with yerrorlines lw 2 lc rgb '%s' title '%s (mean, min-max over seeds)'"
                     % (scol(c), scol(c) + 1, scol(c) + 2, color, label))
            s.append("'points.dat' using 1:%d with points pt 7 ps 0.6 lc rgb '%s' notitle" % (col(c), color))
        else:
            s.append("'points.dat' using 1:%d with linespoints lw 2 pt 7 lc rgb '%s' title '%s'" % (col(c), color, label))
        return s

    specs = [("acceleration.png", "Maximum car body acceleration", "max |a| (m/s^2)",
              [("v_acc_max_m_per_s2", "vertical"), ("l_acc_max_m_per_s2", "lateral")], False, False),
             ("dynamic_load.png", "Dynamic load coefficient (a_max / g)", "a_max / g",
              [("v_dynamic_load_coefficient", "vertical"), ("l_dynamic_load_coefficient", "lateral")], False, False),
             ("sperling.png", "Sperling index (GB 5599-85), freight grade bands", "W",
              [("v_sperling", "vertical"), ("l_sperling", "lateral")], True, False),
             ("life.png", "Shortest fatigue life", "life (km)", [("life_km", "life")], False, True)]
    colors = ["#1f4e9c", "#c0392b"]
    for png, title, ylabel, curves, bands, logy in specs:
        if all(all(r[c] is None for r in done) for c, _ in curves):
            continue
        series = []
        for (c, label), color in zip(curves, colors):
            series += series_for(c, label, color)
        ymax = max((r[c] for c, _ in curves for r in done if r[c] is not None), default=0)
        script = _gnuplot_script(png, title, xl, ylabel, series, bands, logy, ymax)
        with open(os.path.join(out_dir, png + ".gp"), "w") as f:
            f.write(script)
        (batch or own).add(out_dir, png + ".gp", png)
        made.append(png)  # (Batch.run raises when one is not made)
    own.run()
    return made


MD_COLUMNS = [  # (column, heading, scale, format)
    ("v_acc_max_m_per_s2", "max a vert. m/s²", 1, "%.2f"), ("l_acc_max_m_per_s2", "max a lat. m/s²", 1, "%.2f"),
    ("v_dynamic_load_coefficient", "a_max/g vert.", 1, "%.3f"), ("l_dynamic_load_coefficient", "a_max/g lat.", 1, "%.3f"),
    ("v_sperling", "W vert.", 1, "%.2f"), ("l_sperling", "W lat.", 1, "%.2f"), ("y_over_q_max", "Y/Q", 1, "%.3f"),
    ("unloading_max", "ΔP/P", 1, "%.3f"), ("lateral_force_max_N", "H kN", 1e-3, "%.1f"), ("life_km", "life km", 1, "%.3g")]


def markdown(keys, rows):
    """The sweep table as Markdown (for docs/ and the report): one row per point, the matrix values, the
    figures (maxima over the sensors and wheels; W the larger of record and window maximum; safety figures
    held for the safety window) and, for a failed point, its reason."""
    head = ["point"] + keys + [h for _, h, _, _ in MD_COLUMNS]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for r in rows:
        cells = [r["id"]] + ["" if r.get(k) is None else str(r[k]) for k in keys]
        if r["state"] != "done":
            cells += ["**%s**%s" % (r["state"], (": " + r["reason"].replace("|", "\\|")) if r.get("reason") else "")]
            cells += [""] * (len(MD_COLUMNS) - 1)
        else:
            cells += ["" if r.get(c) is None else f % (r[c] * k) for c, _, k, f in MD_COLUMNS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def run(out, sweep, batch=None):
    keys, rows = table(out, sweep)
    columns = ["id", "state"] + keys + [f[0] for f in FIGURES] + SAFETY + ["reason"]
    atomic.write_text(os.path.join(out, "sweep_table.csv"), _csv(rows, columns))
    atomic.write_json(os.path.join(out, "sweep_table.json"), {"sweep": sweep["id"], "hash": sweep["hash"],
                                                              "columns": columns, "rows": rows})
    atomic.write_text(os.path.join(out, "sweep_table.md"), markdown(keys, rows))
    group_keys, groups = spread(sweep, keys, rows)
    atomic.write_json(os.path.join(out, "sweep_spread.json"), {"sweep": sweep["id"], "group_keys": group_keys,
                                                               "seed_keys": sweep["seed_keys"], "groups": groups})
    made = plots(os.path.join(out, "report"), sweep, keys, rows, group_keys, groups, batch)
    return keys, rows, groups, made
