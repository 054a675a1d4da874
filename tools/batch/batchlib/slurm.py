"""The Slurm engine: the points that are not complete go into one job array (`sbatch --array=LIST%LIMIT`),
each task `railflex-batch run-case OUT INDEX` (the local pool's worker), and an aggregation job with
`--dependency=afterok:ARRAY` runs `railflex-batch aggregate OUT` after it. A failing case is recorded by
its task, which still exits 0 (failures never block the aggregation); a cancelled or killed task leaves
its case incomplete, the aggregation job is then dropped (--kill-on-invalid-dep=yes) and a rerun submits
what is missing. Every client call names SLURM_CONF when it is set. What a task costs besides its case and what
this engine does about it: docs/batch.md "Engines" and docs/PERFORMANCE.md (round 7)."""
import os
import shlex
import shutil
import subprocess
import sys
import time

from . import atomic, casework


class SlurmError(Exception):
    pass


def _call(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    except FileNotFoundError:
        raise SlurmError("Slurm not reachable: %s is not installed (tried `%s`)" % (cmd[0], " ".join(cmd)))
    except subprocess.TimeoutExpired:
        raise SlurmError("Slurm not reachable: `%s` did not answer within 60 s" % " ".join(cmd))
    return r


def _conf():
    return "SLURM_CONF=%s" % os.environ["SLURM_CONF"] if "SLURM_CONF" in os.environ else "the default slurm.conf"


def check_reachable():
    for tool in ("sbatch", "squeue", "scontrol"):
        if shutil.which(tool) is None:
            raise SlurmError("Slurm not reachable: `%s` is not on PATH (package slurm-client)" % tool)
    r = _call(["scontrol", "ping"])
    if r.returncode != 0 or "UP" not in r.stdout:
        raise SlurmError("Slurm not reachable: tried `scontrol ping` with %s: %s"
                         % (_conf(), (r.stdout + r.stderr).strip() or "exit %d" % r.returncode))


def _sbatch(args, script):
    r = _call(["sbatch", "--parsable"] + args + [script])
    if r.returncode != 0:
        raise SlurmError("sbatch %s failed (%s): %s" % (" ".join(args), _conf(), r.stderr.strip()))
    return r.stdout.strip().split(";")[0]


def _alive(job_id):
    r = _call(["squeue", "-h", "-j", str(job_id), "-o", "%i %T"])
    return r.returncode == 0 and r.stdout.strip() != ""  # without accounting a finished job is "not found"


def submit(out, sweep, entry, limit, retries, extra_args):
    """Submits the array and the aggregation job. Returns the job ids (None when everything is complete)."""
    check_reachable()
    sdir = os.path.join(out, "slurm")
    os.makedirs(sdir, exist_ok=True)
    old = atomic.read_json(os.path.join(sdir, "jobs.json")) or {}
    for key in ("array", "aggregate"):
        if old.get(key) and _alive(old[key]):
            if key == "array":
                raise SlurmError("the sweep's array job %s is still queued or running: wait for it or scancel it"
                                 % old[key])
            _call(["scancel", str(old[key])])  # a stale aggregation job of an earlier submission
    todo = [p["index"] for p in sweep["points"] if casework.state(out, sweep, p)[0] != "done"]
    # the interpreter that runs the engine (sys.executable: resolved once, not the pyenv shim that started it, which
    # costs about 0.3 s a start), with -S: the engine needs the standard library alone, and site's .pth files
    # cost 0.05-0.1 s a start here
    py = shlex.quote(sys.executable) + " -S"
    casework.save_hashes(os.path.join(sdir, "build.json"), casework.program_files(sweep))
    env = "export SLURM_CONF=%s\n" % shlex.quote(os.environ["SLURM_CONF"]) if "SLURM_CONF" in os.environ else ""
    task = os.path.join(sdir, "task.sh")
    atomic.write_text(task, "#!/bin/sh\n# one sweep point per array task (railflex batch, docs/batch.md)\n%s"
                            "exec %s %s run-case %s \"$SLURM_ARRAY_TASK_ID\" --retry %d\n"
                      % (env, py, shlex.quote(entry), shlex.quote(out), retries))
    agg = os.path.join(sdir, "aggregate.sh")
    atomic.write_text(agg, "#!/bin/sh\n# after the array: the sweep table, plots and report; then the marker that "
                           "`--wait` watches for\n%sexec %s %s aggregate %s --done-marker %s\n"
                      % (env, py, shlex.quote(entry), shlex.quote(out), shlex.quote(_marker(out))))
    common = ["--chdir", out] + list(extra_args)
    ids = {"array": None, "aggregate": None, "indices": todo}
    if todo:
        spec = ",".join(str(i) for i in todo) + ("%%%d" % limit if limit else "")
        ids["array"] = _sbatch(common + ["--job-name", "rf-" + sweep["id"], "--array", spec,
                                         "--output", os.path.join(sdir, "task-%A_%a.out")], task)
        ids["aggregate"] = _sbatch(common + ["--job-name", "rf-" + sweep["id"] + "-agg", "--dependency",
                                             "afterok:%s" % ids["array"], "--kill-on-invalid-dep=yes",
                                             "--output", os.path.join(sdir, "aggregate-%j.out")], agg)
    else:
        ids["aggregate"] = _sbatch(common + ["--job-name", "rf-" + sweep["id"] + "-agg",
                                             "--output", os.path.join(sdir, "aggregate-%j.out")], agg)
    atomic.write_json(os.path.join(sdir, "jobs.json"), ids)
    return ids


def _marker(out):
    return os.path.join(out, "slurm", "aggregated.json")


def mark_aggregated(path):
    """The aggregation job's last act: its job id in the marker, after the sweep's files are written and synced."""
    atomic.write_json(path, {"job": os.environ.get("SLURM_JOB_ID", ""), "unix_s": time.time()})


def wait(ids, out, poll_s=0.05, squeue_s=1.0, timeout_s=None):
    """Until the aggregation job has written its marker (this submission's job id), or neither the array nor
    the aggregation job is queued or running any more (a cancelled task drops the aggregation job, which then
    never runs). The marker is a stat every poll_s (on a shared file system its attributes may be cached for a
    few seconds; squeue every squeue_s is the fallback); it used to be squeue alone every 0.5 s, which returned
    0.25 s late on average plus the squeue calls' own time."""
    start = time.monotonic()
    marker, next_squeue = _marker(out), start
    while True:
        m = atomic.read_json(marker)
        if m and ids.get("aggregate") and str(m.get("job")) == str(ids["aggregate"]):
            return
        now = time.monotonic()
        if now >= next_squeue:
            if not any(ids.get(k) and _alive(ids[k]) for k in ("aggregate", "array")):
                return
            next_squeue = now + squeue_s
        if timeout_s and now - start > timeout_s:
            raise SlurmError("jobs %s still running after %g s" % (ids, timeout_s))
        time.sleep(poll_s)
