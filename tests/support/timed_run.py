#!/usr/bin/env python3
"""One benchmark run of `railflex run` and its figures in one line (the C80B ride benchmarks, docs/PERFORMANCE.md):
the CPU time of the child (user + system), the real-time factor on it, the wall time and the integrator's
statistics from OUT/summary.json. No assertion on times.
usage: timed_run.py NAME DISTANCE_M OUT COMMAND...   (COMMAND writes OUT/summary.json; its exit code is passed on)"""
import json, resource, subprocess, sys, time


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    name, dist, out, cmd = sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4:]
    t0 = time.monotonic()
    rc = subprocess.call(cmd)
    wall = time.monotonic() - t0
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = ru.ru_utime + ru.ru_stime
    if rc != 0:
        sys.exit(rc)
    s = json.load(open(out + "/summary.json"))
    st, t = s["steps"], s["integrator"]["t_end_s"]
    print("%-13s %6.0f m, %6.2f s simulated: CPU %8.2f s, real-time factor (CPU) %6.3f; wall %8.2f s; %d steps, "
          "%d rhs (+%d for %d Jacobians), %d error-test and %d Newton failures, smallest step %.2e s"
          % (name, dist, t, cpu, t / cpu, wall, st["steps"], st["rhs_evals"], st["rhs_evals_for_jacobian"],
             st["jacobian_evals"], st["error_test_failures"], st["newton_failures"], st["min_step_s"]))


if __name__ == "__main__":
    main()
