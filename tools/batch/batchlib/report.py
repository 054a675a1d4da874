"""Static HTML reports: one self-contained folder per sweep (OUT/report/: index.html, its plots, its
table) and per job (CASE_DIR/report/: the ride figures, the safety figures, the life contour when the job
made one, provenance). No scripts, no external files: it opens in any browser."""
import datetime
import html
import os
import shutil

from . import atomic, gnuplot

STYLE = """body{font-family:DejaVu Sans,Arial,sans-serif;margin:24px;color:#222}
table{border-collapse:collapse;font-size:13px;margin:8px 0 20px}th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}
th{background:#eef}td.l,th.l{text-align:left}.failed{background:#fdd}.pending,.running{background:#ffd}
img{max-width:100%;border:1px solid #ccc;margin:6px 0}code{background:#f4f4f4;padding:1px 3px}"""


def _fmt(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return "%.4g" % v
    return html.escape(str(v))


def _table(columns, rows, cls=None):
    out = ["<table><tr>" + "".join("<th class='l'>%s</th>" % html.escape(c) for c in columns) + "</tr>"]
    for r in rows:
        c = " class='%s'" % html.escape(r.get(cls, "")) if cls else ""
        out.append("<tr%s>" % c + "".join("<td%s>%s</td>" % (" class='l'" if not isinstance(r.get(k), float) else "",
                                                             _fmt(r.get(k))) for k in columns) + "</tr>")
    return "\n".join(out + ["</table>"])


def _page(title, body):
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>%s</title><style>%s</style>"
            "</head><body>\n<h1>%s</h1>\n%s\n</body></html>\n" % (html.escape(title), STYLE, html.escape(title), body))


def sweep_report(out, sweep, columns, rows, groups, plots, revision):
    d = os.path.join(out, "report")
    os.makedirs(d, exist_ok=True)
    n = {s: sum(r["state"] == s for r in rows) for s in ("done", "failed", "running", "pending")}
    body = ["<p>Sweep <code>%s</code>: %d points, %d done, %d failed, %d running, %d pending.</p>"
            % (html.escape(sweep["id"]), len(rows), n["done"], n["failed"], n["running"], n["pending"])]
    for p in plots:
        body.append("<h2>%s</h2><img src='%s' alt='%s'>" % (html.escape(p[:-4].replace("_", " ")), p, html.escape(p)))
    body.append("<h2>Sweep table</h2>" + _table(columns, rows, "state"))
    if groups and any(g["n"] > 1 for g in groups):
        gcols = [k for k in groups[0] if not k.endswith("_values")]
        body.append("<h2>Spread across seeds</h2>" + _table(gcols, groups))
    body.append("<h2>Provenance</h2><table>%s</table>" % "".join(
        "<tr><th class='l'>%s</th><td class='l'>%s</td></tr>" % (html.escape(k), html.escape(str(v))) for k, v in [
            ("sweep file", sweep["file"]), ("sweep hash", sweep["hash"]), ("case", sweep["case"]),
            ("program", sweep["program"]), ("fixed overrides", " ".join(sweep["set"]) or "none"),
            ("git revision", revision), ("made", datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"))]))
    body.append("<p>Per-job reports: %s</p>" % ", ".join(
        "<a href='../cases/%s/report/index.html'>%s</a>" % (html.escape(r["id"]), html.escape(r["id"]))
        for r in rows if r["state"] == "done"))
    atomic.write_text(os.path.join(d, "index.html"), _page("railflex sweep %s" % sweep["id"], "\n".join(body)))
    return os.path.join(d, "index.html")


def _windows_plot(d, ride, batch):
    """sperling_windows.png: W of every window against its start time, per sensor and direction, with the
    grade-1 limit (3.5), queued in BATCH (a gnuplot.Batch); None when there are no windows or no gnuplot."""
    sensors = ride.get("sensors", [])
    window_s = (ride.get("method") or {}).get("window_s", 5.0)
    if not sensors or not any(s["vertical"]["sperling_windows"] for s in sensors) or shutil.which("gnuplot") is None:
        return None
    with open(os.path.join(d, "windows.dat"), "w") as f:
        for s in sensors:
            for axis in ("vertical", "lateral"):
                f.write("# %s %s\n" % (s["name"], axis))
                for k, w in enumerate(s[axis]["sperling_windows"]):  # each window as a flat segment
                    f.write("%r %r\n%r %r\n" % (k * window_s, w, (k + 1) * window_s, w))
                f.write("\n\n")
    series = ["'windows.dat' index %d using 1:2 with lines lw 2 title '%s %s'" % (i, s["name"], axis)
              for i, (s, axis) in enumerate((s, a) for s in sensors for a in ("vertical", "lateral"))]
    script = "\n".join([
        "set terminal pngcairo noenhanced size 900,480 font 'DejaVu Sans,11'", "set output 'sperling_windows.png'",
        "set title 'Sperling index per %g s window (GB 5599-85)'" % window_s, "set xlabel 'time (s)'",
        "set ylabel 'W'", "set grid", "set key below", "set yrange [0:*]",
        "set arrow from graph 0, first 3.5 to graph 1, first 3.5 nohead dt 2 lc rgb '#555555'",
        "set label 'grade 1 limit 3.5' at graph 0.01, first 3.6 font ',9'", "plot " + ", ".join(series)]) + "\n"
    with open(os.path.join(d, "sperling_windows.gp"), "w") as f:
        f.write(script)
    batch.add(d, "sperling_windows.gp", "sperling_windows.png")
    return "sperling_windows.png"


def job_report(case_dir, title, batch=None):
    """CASE_DIR/report/index.html from ride.json, fatigue_summary.json, summary.json and life.png. batch: a
    gnuplot.Batch that draws its plot later with the others (None: drawn here)."""
    own = gnuplot.Batch()
    d = os.path.join(case_dir, "report")
    os.makedirs(d, exist_ok=True)
    ride = atomic.read_json(os.path.join(case_dir, "ride.json")) or {}
    summary = atomic.read_json(os.path.join(case_dir, "summary.json")) or {}
    body = []
    rows = []
    for s in ride.get("sensors", []):
        for axis in ("vertical", "lateral"):
            a = s[axis]
            rows.append({"sensor": s["name"], "direction": axis, "max |a| m/s^2": a["max_abs_m_per_s2"],
                         "a_max/g": a["dynamic_load_coefficient"], "W record": a["sperling_record"],
                         "W window max": a["sperling_window_max"], "grade": "%d (%s)" % (a["grade"], a["grade_name"])})
    body.append("<h2>Ride quality (GB 5599-85)</h2><p>%s stream.</p>" % ("Complete" if ride.get("complete") else "INCOMPLETE"))
    if rows:
        body.append(_table(list(rows[0]), rows))
    png = _windows_plot(d, ride, batch or own)
    own.run()
    if png:
        body.append("<img src='%s' alt='Sperling per window'>" % png)
    if ride.get("wheels"):
        body.append("<h2>Running safety</h2>" + _table(
            ["wheelset", "side", "y_over_q_peak", "y_over_q_held", "unloading_peak", "unloading_held"], ride["wheels"]))
    if ride.get("wheelsets"):
        body.append(_table(["wheelset", "lateral_force_peak_N", "lateral_force_held_N", "lateral_force_limit_N"],
                           ride["wheelsets"]))
    fat = atomic.read_json(os.path.join(case_dir, "fatigue_summary.json"))
    for png, caption in (("life.png", "Life contour"), ("loads.png", "Load histories")):
        if os.path.exists(os.path.join(case_dir, png)):
            shutil.copyfile(os.path.join(case_dir, png), os.path.join(d, png))
            body.append("<h2>%s</h2><img src='%s' alt='%s'>" % (caption, png, caption))
    if fat and fat.get("worst"):
        w = fat["worst"]
        body.append("<p>Shortest life %s km at node %s (%s).</p>" % (_fmt(w.get("life_km")), _fmt(w.get("node_id")),
                                                                   _fmt(w.get("element_set"))))
    prov = [(k, summary[k]) for k in ("case_id", "case_file", "case_sha256", "seed", "overrides") if k in summary]
    prov += [("build", summary["build"])] if "build" in summary else []
    prov.append(("ride method", ride.get("method", "")))
    body.append("<h2>Provenance</h2><table>%s</table>" % "".join(
        "<tr><th class='l'>%s</th><td class='l'>%s</td></tr>" % (html.escape(k), html.escape(str(v))) for k, v in prov))
    atomic.write_text(os.path.join(d, "index.html"), _page(title, "\n".join(body)))
    return os.path.join(d, "index.html")
