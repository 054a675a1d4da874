"""One point of a sweep: its folder OUT/cases/ID, its state (done, stale, failed, running, pending) read from
markers, and running it (railflex run or job, then railflex ride) with retries. The same code runs under
the local pool and as a Slurm array task. A case is complete only when result.json, written atomically
last, says so for this sweep and for the build that now runs it (the programs, the railflex libraries and
the plugin files the point loaded: "build" in result.json, docs/batch.md); anything else is redone from an
empty folder. Durability (docs/batch.md "Durability"): the programs sync their files' data before they rename
them; the point's folder is synced once before result.json is written, so that result.json never reaches the
disk before the names of the files it vouches for; result.json is synced, then the folder once more."""
import glob
import hashlib
import os
import shutil
import signal
import socket
import subprocess
import time

from . import atomic

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # libexec/railflex: the programs


def program(name):
    return os.path.join(HERE, "railflex-" + name)


def case_dir(out, point):
    return os.path.join(out, "cases", point["id"])


_sha_cache = {}


def _sha256(path):
    """The file's SHA-256, cached per (path, size, mtime) for this process; None when it cannot be read."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    key = (path, st.st_size, st.st_mtime_ns)
    if key not in _sha_cache:
        h = hashlib.sha256()
        try:
            with open(path, "rb") as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    h.update(block)
        except OSError:
            return None
        _sha_cache[key] = h.hexdigest()
    return _sha_cache[key]


def save_hashes(path, files):
    """Writes the files' SHA-256 with the size and mtime they were hashed at (JSON: path -> [size, mtime_ns,
    sha]): the Slurm engine hashes the programs once at submission, and each task preloads them
    (preload_hashes) instead of hashing the 31 MB of a run point again (54 ms of CPU a task here)."""
    entries = {}
    for f in files:
        try:
            st = os.stat(f)
        except OSError:
            continue
        sha = _sha256(f)
        if sha is not None:
            entries[f] = [st.st_size, st.st_mtime_ns, sha]
    atomic.write_json(path, entries, durable=False)


def preload_hashes(path):
    """Fills this process's hash cache from save_hashes' file (absent or unreadable: nothing). An entry is used
    only while its file keeps the size and mtime it was hashed at: the same rule as the cache itself, so a
    rebuilt program is hashed afresh."""
    for f, (size, mtime_ns, sha) in (atomic.read_json(path) or {}).items():
        _sha_cache[(f, size, mtime_ns)] = sha


def program_files(sweep):
    """The railflex build a point runs on: the programs its commands start (railflex run and ride; for a job
    every railflex program and script, since its stages run them) and the railflex shared libraries they load."""
    if sweep["program"] == "job":
        files = [f for f in glob.glob(os.path.join(HERE, "*")) if os.path.isfile(f) and
                 not os.path.basename(f).startswith("railflex-batch")]
    else:
        files = [program("run"), program("ride")]
    files += glob.glob(os.path.join(os.path.dirname(os.path.dirname(HERE)), "lib", "librailflex*.so*"))
    return sorted(set(os.path.realpath(f) for f in files))


def plugin_files(d):
    """The plugin files the point's run loaded, as its summary.json names them."""
    s = atomic.read_json(os.path.join(d, "summary.json")) or {}
    return sorted(set(os.path.realpath(p["file"]) for p in s.get("plugins", []) if p.get("file")))


def fingerprint(files):
    return {f: _sha256(f) for f in files}


def changed_build(recorded):
    """The files of a point's recorded build that differ now (rebuilt, or gone), as short names; [] when the
    build is the same. A result that recorded no build is taken as of another build."""
    if not isinstance(recorded, dict) or not recorded:
        return ["(no build recorded)"]
    return [os.path.basename(f) for f, sha in sorted(recorded.items()) if _sha256(f) != sha]


def state(out, sweep, point):
    """('done'|'stale'|'failed'|'running'|'pending', detail). stale: complete for this sweep but computed by
    another build (detail["reason"] names the files that changed): it is computed again."""
    d = case_dir(out, point)
    r = atomic.read_json(os.path.join(d, "result.json"))
    if r and r.get("sweep_hash") == sweep["hash"] and r.get("set") == point["set"]:
        changed = changed_build(r.get("build"))
        if not changed:
            return "done", r
        return "stale", {"reason": "computed by another build: %s changed since" % ", ".join(changed)}
    f = atomic.read_json(os.path.join(d, "failed.json"))
    run = atomic.read_json(os.path.join(d, "running.json"))
    if run and _alive(run):
        return "running", run
    if f and f.get("sweep_hash") == sweep["hash"]:
        return "failed", f
    return "pending", run


def _alive(run):
    if run.get("host") != socket.gethostname():
        return True  # another node's worker: trust the marker (Slurm knows; status says where it runs)
    try:
        os.kill(int(run.get("pid", -1)), 0)
        return True
    except (OSError, ValueError):
        return False


_child = None


def _on_term(signum, frame):
    """Stops the running command (SIGTERM, SIGKILL after 5 s) and exits 128 + signum. The handler runs inside
    _step's Popen.wait(), which holds the Popen's wait lock: Popen.wait() or poll() here could not take it (a
    wait(5) here always slept its 5 s out), so the command is reaped with os.waitpid."""
    if _child is not None and _child.returncode is None:
        _child.terminate()
        deadline = time.monotonic() + 5
        try:
            while os.waitpid(_child.pid, os.WNOHANG)[0] == 0:
                if time.monotonic() > deadline:
                    _child.kill()
                    os.waitpid(_child.pid, 0)
                    break
                time.sleep(0.005)
        except ChildProcessError:
            pass  # reaped already
    raise SystemExit(128 + signum)


def _step(cmd, log):
    global _child
    with open(log, "ab") as f:
        f.write(("$ " + " ".join(cmd) + "\n").encode())
        f.flush()
        _child = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT)
        rc = _child.wait()
        _child = None
    return rc


def _tail(log, n=6):
    try:
        with open(log, errors="replace") as f:
            lines = [l.rstrip() for l in f if l.strip() and not l.startswith("$ ")]
        return lines[-n:]
    except OSError:
        return []


def _cause(log):
    """The failed program's own message: the last line of its log that is not a wrapper's summary (railflex
    job names the failed stage after the stage's own message, which is the cause), at most 300 characters."""
    lines = _tail(log, 20)
    own = [l for l in lines if not l.startswith("railflex job: stage ")]
    line = (own or lines or [""])[-1].strip()
    return line[:300] + ("..." if len(line) > 300 else "")


def commands(sweep, point, d):
    sets = []
    for s in sweep["set"] + point["set"]:
        sets += ["--set", s]
    if sweep["program"] == "job":
        first = [program("job"), sweep["case"], "--out", d, "--quiet"] + sets
    else:
        first = [program("run"), sweep["case"], "--out", d, "--quiet"] + sets
    ride = [program("ride"), "--log", os.path.join(d, "run.lcmlog"), "--out", d, "--quiet"]
    for s in sweep["ride"].get("sensors", []):
        ride += ["--sensor", s]
    for key, opt in (("window_s", "--window-s"), ("safety_window_s", "--safety-window-s")):
        if key in sweep["ride"]:
            ride += [opt, repr(float(sweep["ride"][key]))]
    return [first, ride]


def _record_done(d, result):
    """The point is complete: its outputs' names made durable (their data the programs synced), then
    result.json, the completion marker, written last and synced, then its own name."""
    atomic.fsync_dir(d)
    atomic.write_json(os.path.join(d, "result.json"), result, durable=True)
    os.remove(os.path.join(d, "running.json"))
    atomic.fsync_dir(d)


def run(out, sweep, point, retries, on_computed=None, process_started_s=None):
    """Runs the point (up to 1 + retries attempts) unless it is complete. Returns its final state.
    on_computed(): called once the point's commands are over (done or failed for good), before its markers
    are written and synced: the pool frees the point's slot then, so that the next point computes while this
    one waits for the disk. process_started_s: when the process that runs the point started (a Slurm task's
    run-case), recorded in result.json beside started_unix_s (its commands' start) and wall_s."""
    st, _ = state(out, sweep, point)
    if st == "done":
        return "done"
    signal.signal(signal.SIGTERM, _on_term)
    d = case_dir(out, point)
    attempts = 0
    while True:
        attempts += 1
        shutil.rmtree(d, ignore_errors=True)  # an incomplete result is redone from nothing
        os.makedirs(d)
        atomic.write_json(os.path.join(d, "running.json"), {  # a hint for status, not synced (docs/batch.md)
            "pid": os.getpid(), "host": socket.gethostname(), "started_unix_s": time.time(), "attempt": attempts,
            "slurm_job": os.environ.get("SLURM_JOB_ID", "")}, durable=False)
        log = os.path.join(d, "case.log")
        start = time.time()
        reason = None
        programs = fingerprint(program_files(sweep))
        for cmd in commands(sweep, point, d):
            rc = _step(cmd, log)
            if rc != 0:
                what = os.path.basename(cmd[0])
                reason = ("%s exited with %d" % (what, rc) if rc > 0 else "%s was killed by signal %d" % (what, -rc))
                cause = _cause(log)
                if cause:
                    reason += ": " + cause
                break
        if reason is None and fingerprint(programs) != programs:
            reason = "the railflex build changed while the point ran: %s" % ", ".join(changed_build(programs))
        if reason is None:
            build = dict(programs)
            build.update(fingerprint(plugin_files(d)))
            result = {"point": point["id"], "index": point["index"], "values": point["values"], "set": point["set"],
                      "sweep_hash": sweep["hash"], "build": build, "attempts": attempts, "started_unix_s": start,
                      "wall_s": time.time() - start}
            if process_started_s is not None:
                result["process_started_unix_s"] = process_started_s
            if on_computed:
                on_computed()
            _record_done(d, result)
            return "done"
        failed = {"point": point["id"], "sweep_hash": sweep["hash"], "reason": reason, "attempts": attempts,
                  "log_tail": _tail(log)}
        if attempts > retries:
            if on_computed:
                on_computed()
            # not synced: a failed.json lost in a power cut leaves the point pending, and a failed point is
            # attempted again by every sweep run anyway
            atomic.write_json(os.path.join(d, "failed.json"), failed, durable=False)
            os.remove(os.path.join(d, "running.json"))
            return "failed"
