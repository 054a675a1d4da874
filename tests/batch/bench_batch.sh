#!/usr/bin/env bash
# Benchmarks of `railflex batch` (issue 14; docs/PERFORMANCE.md), one script for both engines:
#   tests/batch/bench_batch.sh [pool] [slurm]        (default: both)
# pool:  parallel efficiency of a 48-case sweep on the local pool with J workers (RF_BENCH_JOBS, default 2).
#        The cases: the demonstration mass on a spring-damper, 48 masses (RF_BENCH_CASES, an even number, for a
#        quick check), T simulated seconds each (RF_BENCH_T_S, default 400: about 0.6 s of work on an idle core).
#        The -j 1 pool's wall and CPU over the baseline are also printed per case, split into the engine's start
#        (once a sweep: Python, the override check, hashing the build) and its bookkeeping per point.
# slurm: overhead per task of Slurm job arrays on the one-node Slurm of test 4: N tasks (RF_BENCH_TASKS,
#        default 4) of about RF_BENCH_CASE_S seconds of CPU work each (default 60, calibrated on one case);
#        the array with 2 tasks at a time and, unless RF_BENCH_SLURM_LIMIT1=0, with one at a time (--limit 1),
#        whose excess over the baseline is Slurm's own cost without the 2-vCPU machine's two-at-once slowdown,
#        split into the cases' own wall under Slurm and everything else; then the local pool -j 2 (unless
#        RF_BENCH_SLURM_POOL=0) and a timeline of each array from the daemons' logs (slurm_timeline.py).
#        RF_BENCH_SLURM_T_END_S skips the calibration; RF_BENCH_KEEP=DIR keeps the logs and result files;
#        RF_BENCH_SLURM_DEBUG sets both daemons' log level (default slurmctld info, slurmd verbose).
# Baseline, measured in the same run: the same cases one after the other, `railflex run` + `railflex ride`
# called directly (no engine), run in two halves that bracket the engine's run in time, so that a load that
# drifts during the benchmark weighs on both alike. Every phase's CPU time (user + system of it and its
# children, /usr/bin/time) is printed beside its wall time: the CPU time does not depend on the load, the wall
# time does. This machine is a shared 2-core VM: the load average is printed before and after each phase.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/slurm_lib.sh"
keep() { # RF_BENCH_KEEP=DIR: the Slurm logs, the phases and every result.json / jobs.json kept for a timeline
  [ -n "${RF_BENCH_KEEP:-}" ] || return 0
  mkdir -p "$RF_BENCH_KEEP"
  (cd "$TMP" && find . \( -name result.json -o -name jobs.json -o -name phases -o -path ./cases -o -name '*.log' -o -name 'task-*.out' \
    -o -name 'aggregate-*.out' -o -name slurm.conf -o -name jobcomp.txt -o -name 'time.*' \) -print0 |
    tar -cf - --null -T -) | tar -xf - -C "$RF_BENCH_KEEP"
}
trap 'keep; slurm_stop; cleanup_batch' EXIT
parts=("$@"); [ ${#parts[@]} -gt 0 ] || parts=(pool slurm)
CASE=$BENCH_CASE
SETS=(--set 'output.channels=["mass.*"]')
loadavg() { cut -d' ' -f1 /proc/loadavg; }
sweep_file() { # sweep_file ID T_S MASS... -> $TMP/ID.toml (lib.sh's mass_sweep)
  local id=$1 t=$2; shift 2
  mass_sweep "$TMP/$id.toml" "$id" "$t" "$(echo "$@" | tr ' ' ',')"
}

# timed NAME CMD...: runs CMD under /usr/bin/time; appends "NAME wall_s cpu_s load_before load_after" to
# $TMP/phases (wall from the shell's clock; cpu = user + system of CMD and the children it waited for)
timed() {
  local name=$1; shift
  local l0 t0 t1; l0=$(loadavg); t0=$(now)
  /usr/bin/time -f "%U %S" -o "$TMP/time.$name" "$@" >"$TMP/out.$name" 2>&1 || { cat "$TMP/out.$name"; exit 1; }
  t1=$(now)
  echo "$name $t0 $t1 $(awk '{print $1 + $2}' "$TMP/time.$name") $l0 $(loadavg)" >>"$TMP/phases"
}

# the baseline: each case's programs called directly, one after the other (exported for timed's bash -c).
# Each case appends "DIR MASS start_s end_s cpu_s" to $TMP/cases (its wall from bash's clock, its CPU the two
# programs' user + system from /usr/bin/time): the case length, and the baseline beside the engines' per-case wall_s.
serial() { # serial DIR T_S MASS...
  local dir=$1 t=$2; shift 2
  for m in "$@"; do
    local c0=$EPOCHREALTIME
    /usr/bin/time -f "%U %S" -o "$dir.$m.run" "$RAILFLEX" run "$CASE" --out "$dir/$m" --quiet "${SETS[@]}" \
      --set "integrator.t_end_s=$t" --set "body.mass.mass_kg=$m" >/dev/null 2>&1 || return 1
    /usr/bin/time -f "%U %S" -o "$dir.$m.ride" "$RAILFLEX" ride --log "$dir/$m/run.lcmlog" --out "$dir/$m" --quiet \
      --sensor mass=mass >/dev/null 2>&1 || return 1
    echo "$dir $m $c0 $EPOCHREALTIME $(cat "$dir.$m.run" "$dir.$m.ride" | awk '{s += $1 + $2} END {print s}')" >>"$TMP/cases"
  done
}
export -f serial; export RAILFLEX CASE TMP
# (arrays do not export: serial re-creates SETS in the child)
serial_cmd() { echo "SETS=(--set 'output.channels=[\"mass.*\"]'); serial $*"; }

slim() { # slim DIR: the bulky outputs of a finished phase removed (a 60 s case writes about 2 GB), result.json kept
  find "$1" \( -name run.lcmlog -o -name channels.csv \) -delete
}

# calibrate CASE_S -> t_end_s (stdout) whose case (railflex run + railflex ride) takes CASE_S seconds of CPU.
# The CPU time is not proportional to t_end_s (a start of about 0.1 s, and it grows faster than t_end_s: 1.31
# ms a simulated second at 2000 s, 1.50 at 8000 s here), so a short run scaled up misses (a 0.13 s run made
# "60 s" cases of 47-68 s). Three runs: 100 s simulated; about CASE_S / 10 of CPU; then the full length that
# the line c = a + b t through the first two predicts, and t_end_s corrected from that run's own CPU
# (T = t3 (CASE_S - a) / (c3 - a)). Every step is printed (stderr); the report prints the case length the
# baseline measured. RF_BENCH_SLURM_T_END_S skips the calibration (a second run with the first one's value).
calibrate() {
  local target=$1 t=100 c k
  if [ -n "${RF_BENCH_SLURM_T_END_S:-}" ]; then
    echo "calibration skipped: t_end_s = $RF_BENCH_SLURM_T_END_S (RF_BENCH_SLURM_T_END_S)" >&2
    echo "$RF_BENCH_SLURM_T_END_S"; return 0
  fi
  for k in 1 2 3; do
    rm -rf "$TMP/cal"; timed "slurm_cal$k" bash -c "$(serial_cmd "$TMP/cal" "$t" 1000)"
    c=$(awk -v k="slurm_cal$k" '$1 == k {print $4}' "$TMP/phases")
    echo "calibration $k: t_end_s = $t: $c s CPU" >&2
    eval "t$k=$t c$k=$c"
    case $k in
    1) t=$(awk -v t="$t" -v c="$c" -v g="$target" 'BEGIN {printf "%d", t * g / 10 / (c > 0.01 ? c : 0.01)}') ;;
    2) a=$(awk -v t1="$t1" -v c1="$c1" -v t2="$t2" -v c2="$c2" 'BEGIN {
         b = (c2 - c1) / (t2 - t1); a = c1 - b * t1; if (a < 0) a = 0; if (a > c1) a = c1; print a}')
       t=$(awk -v a="$a" -v t2="$t2" -v c2="$c2" -v g="$target" 'BEGIN {printf "%d", t2 * (g - a) / (c2 - a)}') ;;
    esac
  done
  rm -rf "$TMP/cal"
  awk -v a="$a" -v t3="$t3" -v c3="$c3" -v g="$target" 'BEGIN {
    t = t3 * (g - a) / (c3 - a); printf "%d\n", t
    printf "calibration: start %.3f s CPU; t_end_s = %d for %g s cases\n", a, t, g > "/dev/stderr" }'
}

report() { # report PART: the phases' table and the figures (Python: the arithmetic in one place)
  CASE_S=${CASE_S:-60} python3 - "$TMP" "$1" "${J:-2}" "${N:-4}" "${NC:-48}" <<'PY'
import glob, json, os, sys
tmp, part, j, n, nc = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
ph = {}
for line in open(tmp + "/phases"):
    name, t0, t1, cpu, l0, l1 = line.split()
    ph[name] = dict(t0=float(t0), wall=float(t1) - float(t0), cpu=float(cpu), load="%s-%s" % (l0, l1))
def cases_wall(name, out):  # start of the phase to its last result.json: the case phase, without aggregation
    return max(os.stat(p).st_mtime for p in glob.glob(tmp + "/%s/cases/*/result.json" % out)) - ph[name]["t0"]
def engine_start(name, out):  # start of the phase to the first point's commands (result.json's started_unix_s)
    firsts = []
    for p in glob.glob(tmp + "/%s/cases/*/result.json" % out):
        r = json.load(open(p))
        firsts.append(r.get("started_unix_s", os.stat(p).st_mtime - r["wall_s"]))
    return min(firsts) - ph[name]["t0"]
print("%-34s %9s %9s  %s" % ("phase", "wall s", "CPU s", "load average before-after"))
for k, v in ph.items():
    if k.startswith(part):
        print("%-34s %9.1f %9.1f  %s" % (k, v["wall"], v["cpu"], v["load"]))
if part == "pool":
    seq = ph["pool_serial_a"]["wall"] + ph["pool_serial_b"]["wall"]
    seq_cpu = ph["pool_serial_a"]["cpu"] + ph["pool_serial_b"]["cpu"]
    cj = cases_wall("pool_j", "pool_j")
    print("baseline, %d cases one after the other: %.1f s wall (%.2f s a case), %.1f s CPU" % (nc, seq, seq / nc, seq_cpu))
    print("pool -j %d: cases %.1f s, aggregation %.1f s" % (j, cj, ph["pool_j"]["wall"] - cj))
    print("parallel efficiency of the case phase, T_serial / (%d T_pool): %.1f %% (goal >= 90 %%)" % (j, 100 * seq / (j * cj)))
    print("engine CPU overhead (pool -j %d CPU over the baseline's, aggregation included): %+.1f %%"
          % (j, 100 * (ph["pool_j"]["cpu"] / seq_cpu - 1)))
    if "pool_j1" in ph:
        c1 = cases_wall("pool_j1", "pool_j1")
        print("pool -j 1: cases %.1f s (%+.1f %% over the baseline); efficiency against it %.1f %%"
              % (c1, 100 * (c1 / seq - 1), 100 * c1 / (j * cj)))
        s1 = engine_start("pool_j1", "pool_j1")
        print("pool -j 1 over the baseline, a case: %+.1f ms wall = %.1f ms of engine start (%.0f ms once) %+.1f ms "
              "per point; %+.1f ms CPU (the rerun's check + aggregation CPU subtracted)"
              % (1e3 * (c1 - seq) / nc, 1e3 * s1 / nc, 1e3 * s1, 1e3 * (c1 - s1 - seq) / nc,
                 1e3 * (ph["pool_j1"]["cpu"] - ph["pool_rerun"]["cpu"] - seq_cpu) / nc))
    print("rerun of the complete sweep (nothing recomputed: check + aggregation): %.1f s" % ph["pool_rerun"]["wall"])
else:
    seq = ph["slurm_serial_a"]["wall"] + ph["slurm_serial_b"]["wall"]
    case = seq / n
    ideal = seq / 2
    target = float(os.environ.get("CASE_S", "60"))
    base = [l.split() for l in open(tmp + "/cases") if l.split()[0] == tmp + "/sseq"]   # DIR MASS t0 t1 cpu
    walls, cpus = [float(b[3]) - float(b[2]) for b in base], [float(b[4]) for b in base]
    cpu_case = sum(cpus) / len(cpus)
    print("baseline, %d cases one after the other: %.1f s (%.2f s a case); case length measured: %.2f s CPU a case "
          "(%.2f-%.2f; target %g s: %+.1f %%, %s), wall %.2f-%.2f s"
          % (n, seq, case, cpu_case, min(cpus), max(cpus), target, 100 * (cpu_case / target - 1),
             "within +-5 %" if abs(cpu_case / target - 1) <= 0.05 else "OUTSIDE +-5 %", min(walls), max(walls)))
    def commands(out):  # the engine's own per-case wall (result.json's wall_s: its commands, from its start)
        return sum(json.load(open(p))["wall_s"] for p in glob.glob(tmp + "/%s/cases/*/result.json" % out))
    sl = ph["slurm_array"]["wall"]
    print("2 tasks at a time, against the ideal on 2 CPUs (half the baseline, %.1f s):" % ideal)
    print("  Slurm array + afterok aggregation job, submit to the end: %.1f s (%+.1f %% over ideal); overhead per task "
          "%.2f s = %.1f %% of a case (goal <= 5 %% for 60 s cases)"
          % (sl, 100 * (sl / ideal - 1), (sl - ideal) / n, 100 * (sl - ideal) / n / case))
    print("  of which the cases themselves, two at once: %.1f s of case wall against the baseline's %.1f (%+.1f %%)"
          % (commands("sarray"), sum(walls), 100 * (commands("sarray") / sum(walls) - 1)))
    if "slurm_pool" in ph:
        po = ph["slurm_pool"]["wall"]
        print("  local pool -j 2: %.1f s (%+.1f %% over ideal), %.1f s CPU (baseline %.1f); Slurm against the pool "
              "%+.2f s a task" % (po, 100 * (po / ideal - 1), ph["slurm_pool"]["cpu"], sum(cpus), (sl - po) / n))
    if "slurm_array1" in ph:   # one task at a time: Slurm's own cost, without the machine's two-at-once slowdown
        s1 = ph["slurm_array1"]["wall"]
        c1 = commands("sarray1")
        print("one task at a time (--limit 1), against the cases one after the other (%.1f s):" % seq)
        print("  Slurm array --limit 1 + aggregation: %.1f s; overhead per task %.2f s = %.1f %% of a case "
              "(goal <= 5 %% for 60 s cases)" % (s1, (s1 - seq) / n, 100 * (s1 - seq) / n / case))
        print("  split: the cases' own wall under Slurm %.1f s against the baseline's %.1f s (%+.2f s a case, %+.1f %%); "
              "everything else (Slurm, the engine, the aggregation job) %.2f s a task = %.1f %% of a case"
              % (c1, sum(walls), (c1 - sum(walls)) / n, 100 * (c1 / sum(walls) - 1), (s1 - c1) / n,
                 100 * (s1 - c1) / n / case))
PY
}

for part in "${parts[@]}"; do
  case "$part" in
  pool)
    T=${RF_BENCH_T_S:-400}; J=${RF_BENCH_JOBS:-2}; NC=${RF_BENCH_CASES:-48}; H=$((NC / 2))
    masses=($(seq 800 10 $((800 + 10 * (NC - 1)))))
    sweep_file bench48 "$T" "${masses[@]}"
    sweep_file bench48_1 "$T" "${masses[@]}"
    timed pool_serial_a bash -c "$(serial_cmd "$TMP/seq" "$T" "${masses[@]:0:H}")"
    timed pool_j "$RAILFLEX" batch "$TMP/bench48.toml" --out "$TMP/pool_j" -j "$J"
    timed pool_serial_b bash -c "$(serial_cmd "$TMP/seq" "$T" "${masses[@]:H:H}")"
    [ "${RF_BENCH_POOL_J1:-1}" = 1 ] && timed pool_j1 "$RAILFLEX" batch "$TMP/bench48_1.toml" --out "$TMP/pool_j1" -j 1
    timed pool_rerun "$RAILFLEX" batch "$TMP/bench48.toml" --out "$TMP/pool_j" -j "$J"
    report pool ;;
  slurm)
    N=${RF_BENCH_TASKS:-4}; CASE_S=${RF_BENCH_CASE_S:-60}
    T=$(calibrate "$CASE_S") || exit 1
    masses=($(seq 900 10 $((900 + 10 * (N - 1)))))
    half=$((N / 2))
    sweep_file bench_slurm "$T" "${masses[@]}"; sweep_file bench_pool "$T" "${masses[@]}"
    # millisecond timestamps in the daemons' logs, for the timeline (RF_BENCH_KEEP); the bench's config only
    # (slurmctld's info level logs the allocations and completions, slurmd's verbose level the task's start and exit)
    SLURM_EXTRA_CONF=$(printf 'LogTimeFormat=iso8601_ms\nSlurmctldDebug=%s\nSlurmdDebug=%s' \
      "${RF_BENCH_SLURM_DEBUG:-info}" "${RF_BENCH_SLURM_DEBUG:-verbose}")
    slurm_start || exit 1
    timed slurm_serial_a bash -c "$(serial_cmd "$TMP/sseq" "$T" "${masses[@]:0:half}")"; slim "$TMP/sseq"
    timed slurm_array "$RAILFLEX" batch "$TMP/bench_slurm.toml" --engine slurm --out "$TMP/sarray" --wait
    slim "$TMP/sarray"
    if [ "${RF_BENCH_SLURM_LIMIT1:-1}" = 1 ]; then
      sweep_file bench_slurm1 "$T" "${masses[@]}"
      timed slurm_array1 "$RAILFLEX" batch "$TMP/bench_slurm1.toml" --engine slurm --limit 1 --out "$TMP/sarray1" --wait
      slim "$TMP/sarray1"
    fi
    timed slurm_serial_b bash -c "$(serial_cmd "$TMP/sseq" "$T" "${masses[@]:half}")"; slim "$TMP/sseq"
    [ "${RF_BENCH_SLURM_POOL:-1}" = 1 ] && timed slurm_pool "$RAILFLEX" batch "$TMP/bench_pool.toml" --out "$TMP/spool" -j 2
    report slurm
    echo "timeline, 2 tasks at a time (tests/batch/slurm_timeline.py; seconds):"
    python3 "$(dirname "$0")/slurm_timeline.py" "$TMP" slurm_array sarray
    if [ "${RF_BENCH_SLURM_LIMIT1:-1}" = 1 ]; then
      echo "timeline, one task at a time:"
      python3 "$(dirname "$0")/slurm_timeline.py" "$TMP" slurm_array1 sarray1
    fi ;;
  *) echo "bench_batch.sh: unknown part '$part' (expected pool, slurm)" >&2; exit 2 ;;
  esac
done
