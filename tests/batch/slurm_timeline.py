#!/usr/bin/env python3
"""Where a Slurm sweep's seconds go (docs/PERFORMANCE.md, "Batch sweeps", round 7): a timeline of one
`railflex batch --engine slurm --wait` phase of tests/batch/bench_batch.sh, from what RF_BENCH_KEEP=DIR kept:

  slurm_timeline.py DIR PHASE OUT       e.g. slurm_timeline.py /tmp/keep slurm_array1 slurm1

Sources: the phase's start and end (DIR/phases: the shell's clock around the engine), slurmctld.log and
slurmd.log (LogTimeFormat=iso8601_ms: millisecond timestamps, local time), each task's result.json
(process_started_unix_s: run-case's first statement; started_unix_s and wall_s: its commands) and
DIR/OUT/slurm/jobs.json (the array and aggregation job ids). Prints one line per task and the phase's
totals; every interval in seconds."""
import datetime
import glob
import json
import os
import re
import sys

TS = re.compile(r"^\[(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3})\] (.*)$")


def stamp(text):
    return datetime.datetime.fromisoformat(text).timestamp()  # the daemons log local time; so does this


def log_lines(path):
    for line in open(path, errors="replace"):
        m = TS.match(line.rstrip("\n"))
        if m:
            yield stamp(m.group(1)), m.group(2)


class _default(dict):
    def __init__(self, d, value):
        super().__init__(d)
        self.value = value

    def __missing__(self, key):
        return self.value


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    keep, phase, out = sys.argv[1:]
    ph = {}
    for line in open(os.path.join(keep, "phases")):
        f = line.split()
        ph[f[0]] = (float(f[1]), float(f[2]))
    t0, t1 = ph[phase]
    jobs = json.load(open(os.path.join(keep, out, "slurm", "jobs.json")))
    array, agg = jobs["array"], jobs["aggregate"]
    ctld = list(log_lines(glob.glob(os.path.join(keep, "slurm", "log", "slurmctld.log"))[0]))
    slurmd = list(log_lines(glob.glob(os.path.join(keep, "slurm", "log", "slurmd.log"))[0]))

    submit = {}
    alloc, done = {}, {}   # numeric job id -> time; task index of each numeric id
    index = {}
    for t, msg in ctld:
        m = re.match(r"_slurm_rpc_submit_batch_job: JobId=(\d+)", msg)
        if m:
            submit[m.group(1)] = t
        m = re.match(r"(?:sched: Allocate|sched/backfill: _start_job: Started) JobId=(\d+)(?:_(\d+)\((\d+)\))?", msg)
        if m:
            jid = m.group(3) or m.group(1)
            alloc[jid] = t
            index[jid] = (m.group(1), m.group(2))
        m = re.match(r"_job_complete: JobId=(\d+)(?:_(\d+)\((\d+)\))? done", msg)
        if m:
            done[m.group(3) or m.group(1)] = t
    nan = float("nan")  # an event the log level did not record (slurmd logs a task's start and exit at verbose)
    launch, started, exited = {}, {}, {}
    for t, msg in slurmd:  # (the dicts default to nan below)
        m = re.match(r"Launching batch job (\d+)", msg)
        if m:
            launch[m.group(1)] = t
        m = re.match(r"\[(\d+)\.batch\] task 0 \(\d+\) (started|exited)", msg)
        if m:
            (started if m.group(2) == "started" else exited)[m.group(1)] = t

    started, exited = _default(started, nan), _default(exited, nan)
    tasks = sorted((jid for jid, (a, k) in index.items() if a == array), key=lambda j: alloc[j])
    aggid = [jid for jid, (a, k) in index.items() if a == agg]
    results = {}
    for p in glob.glob(os.path.join(keep, out, "cases", "*", "result.json")):
        r = json.load(open(p))
        results[str(r["index"])] = r

    print("phase %s: %d tasks; the engine (railflex batch) submitted %.3f s after the phase's start"
          % (phase, len(tasks), submit[array] - t0))
    cols = ("task", "sched", "launch", "stepd", "python", "setup", "commands", "after", "exit->done", "slot",
            "overhead")
    print("  %-5s %6s %6s %6s %6s %6s %9s %6s %10s %8s %8s" % cols)
    sums = {c: 0.0 for c in cols[1:]}
    for jid in tasks:
        # the moment the task could start: the submission, or the completion that freed its slot (the latest
        # completion before its allocation; with --limit 1 the previous task's)
        prev = max([submit[agg]] + [done[t] for t in tasks if t in done and done[t] <= alloc[jid]])
        k = index[jid][1]
        r = results[k]
        cmd_end = r["started_unix_s"] + r["wall_s"]
        row = {"sched": alloc[jid] - prev, "launch": launch[jid] - alloc[jid], "stepd": started[jid] - launch[jid],
               "python": r.get("process_started_unix_s", nan) - started[jid],  # (nan: an engine before round 7)
               "setup": r["started_unix_s"] - r.get("process_started_unix_s", nan), "commands": r["wall_s"],
               "after": exited[jid] - cmd_end, "exit->done": done[jid] - exited[jid], "slot": done[jid] - prev}
        row["overhead"] = row["slot"] - row["commands"]
        for c in cols[1:]:
            sums[c] += row[c]
        print("  %-5s %s" % (k, " ".join("%*.3f" % (max(6, len(c)), row[c]) for c in cols[1:])))
    prev = max(done[t] for t in tasks)
    n = len(tasks)
    print("  %-5s %s" % ("mean", " ".join("%*.3f" % (max(6, len(c)), sums[c] / n) for c in cols[1:])))
    if aggid:
        a = aggid[0]
        print("aggregation job: sched %.3f, launch %.3f, stepd %.3f, its script %.3f, exit->done %.3f; "
              "the engine's --wait returned %.3f s after it was done"
              % (alloc[a] - prev, launch[a] - alloc[a], started[a] - launch[a], exited[a] - started[a],
                 done[a] - exited[a], t1 - done[a]))
        end = done[a]
    else:
        end = prev
    if any(alloc[b] < done[a] for a, b in zip(tasks, tasks[1:])):  # tasks overlapped: no sum of slots
        print("phase %.3f s: engine start to the array's submission %.3f, the last task done to the aggregation job "
              "done %.3f, --wait's return %.3f" % (t1 - t0, submit[array] - t0, end - prev, t1 - end))
        return
    print("phase %.3f s = engine start to the array's submission %.3f + the aggregation job's submission %.3f + the "
          "tasks' slots %.3f (commands %.3f, the rest %.3f) + the aggregation job %.3f + --wait's return %.3f"
          % (t1 - t0, submit[array] - t0, submit[agg] - submit[array], sums["slot"], sums["commands"],
             sums["overhead"], end - prev, t1 - end))

if __name__ == "__main__":
    main()
