#!/usr/bin/env bash
# Benchmark (make bench, issue 11): the C80B main case (cases/c80b/ride.toml: K6 bogie elements, co-moving
# flexible track, full AAR class 5 excitation) over DISTANCE_M of the route sample at 100 km/h (default the
# whole sample, 7692 m = 277 s of ride), beside its baseline in the same run: the same case on the vertical
# profile only (irregularity = "csv", the record kept beside the case; the linear stand-in car of issue 11's
# "today" no longer exists). Prints the CPU time of the one core each run used (user + system of the
# child), the real-time factor on it, wall time, the integrator's statistics and the load average; no
# assertion on times (docs/PERFORMANCE.md, "Speed of the C80B ride").
. "$(dirname "$0")/../support/script_env.sh"
d=${DISTANCE_M:-7692}
case_file="$root/cases/c80b/ride.toml"
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
echo "C80B ride, ${d} m at 100 km/h; load average before: $(cut -d' ' -f1-3 /proc/loadavg) ($(nproc) cores)"
for m in vertical_only full_class5; do
  extra=()
  [ $m = vertical_only ] && extra=(--set element.track.irregularity=csv
    --set element.track.irregularity_csv=irregularity_class5_vertical.csv)
  python3 "$root/tests/support/timed_run.py" "$m" "$d" "$work/$m" "${pin[@]}" "$railflex" run "$case_file" --set integrator.distance_m="$d" \
    "${extra[@]}" --out "$work/$m" --quiet || { echo "FAIL $m run"; exit 1; }
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg) (a shared machine: compare within the run)"
