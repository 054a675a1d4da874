#!/usr/bin/env bash
# Benchmark (make bench, issue 13): the rigid-flexible C80B (8 modes, the issue's goal) beside the rigid C80B in
# the same run, one after the other on core 0, over DISTANCE_M of the route sample at 100 km/h (default 300 m;
# the issue's figure is the whole sample: DISTANCE_M=7692, about 8 minutes of CPU for the two). Prints the CPU
# time of the run (user + system of the child), the real-time factor on it, the wall time, the integrator's
# statistics and the load average; no assertion on times (docs/PERFORMANCE.md).
. "$(dirname "$0")/../support/script_env.sh"
export OPENBLAS_NUM_THREADS=1
d=${DISTANCE_M:-300}
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
# 8 modes, the issue's benchmark goal (the case's default is every mode up to 30 Hz, 27; docs/job.md)
"$railflex" job --body-model flexible --modes 8 --set integrator.distance_m=10 --out "$work/prep" --quiet >/dev/null 2>&1 ||
  { echo "FAIL preparing the flexible case"; exit 1; }
echo "C80B ride, rigid and flexible (8 modes), ${d} m at 100 km/h; load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for m in rigid flexible; do
  c="$root/cases/c80b/ride.toml"
  [ $m = flexible ] && c="$work/prep/flexbody/case.toml"
  python3 "$root/tests/support/timed_run.py" "$m" "$d" "$work/$m" "${pin[@]}" "$railflex" run "$c" --set integrator.distance_m="$d" \
    --out "$work/$m" --quiet || { echo "FAIL $m run"; exit 1; }
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg) (a shared 2-core machine: compare within the run)"
