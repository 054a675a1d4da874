"""gnuplot scripts run together: one gnuplot process draws every plot of an aggregation (the sweep's plots and
each point's Sperling windows) instead of one process a plot. A start costs about 0.04 s here beyond the plot
itself (3 plots: 0.20-0.23 s in one process, 0.30-0.35 s in three); a 4-point sweep has 7 plots, a 48-point one
51 (docs/PERFORMANCE.md, round 7). Each script still sets its own terminal and output; between two scripts the
driver closes the output (the PNG is complete) and resets every plot setting."""
import os
import subprocess


def _quoted(path):
    return "'%s'" % path.replace("'", "''")  # gnuplot: a quote inside single quotes is doubled


class Batch:
    def __init__(self):
        self.plots = []  # (folder, script, png)

    def add(self, folder, script, png):
        """Queues FOLDER/SCRIPT, which writes FOLDER/PNG (removed now, so that a failed plot is never taken for
        the old one)."""
        try:
            os.remove(os.path.join(folder, png))
        except FileNotFoundError:
            pass
        self.plots.append((folder, script, png))

    def run(self):
        """Draws the queued plots in one gnuplot; raises RuntimeError naming the plots it did not make."""
        if not self.plots:
            return
        lines = []
        for folder, script, _ in self.plots:
            lines += ["cd %s" % _quoted(folder), "load %s" % _quoted(script), "unset output", "reset"]
        r = subprocess.run(["gnuplot"], input="\n".join(lines) + "\n", capture_output=True, text=True)
        missing = [os.path.join(f, p) for f, _, p in self.plots if not os.path.exists(os.path.join(f, p))]
        self.plots = []
        if r.returncode != 0 or missing:
            raise RuntimeError("gnuplot failed on %s: %s" % (", ".join(missing) or "the plots", r.stderr.strip()))
