#!/usr/bin/env bash
# railflex job's distance before the run (tools/job/job_distance.py) under a [frame] speed ramp: for a case with
# t_end_s, the ramp's s(t) - s0 (docs/theory.md, "Frame speed profile") against the solver's own summary.json
# distance_m of the same case run (the engine's closed form, itself checked by tests/engine/test_frame_profile),
# 1e-6 relative (job_distance prints mm); and with --set overrides of the profile's keys in either spelling.
. "$(dirname "$0")/../support/script_env.sh"
C=tests/contact/cases/ramp_spin.toml
check() { # NAME SETS...
  local name=$1; shift
  local sets=() py=() s
  for s in "$@"; do sets+=(--set "$s"); py+=("$s"); done
  local want got
  "$railflex" run $C --quiet --out "$work/$name" "${sets[@]}" || { echo "FAIL $name: run"; failures=$((failures + 1)); return; }
  want=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["distance_m"])' "$work/$name/summary.json")
  got=$(python3 tools/job/job_distance.py $C "${py[@]}")
  if python3 -c 'import sys; w, g = map(float, sys.argv[1:]); sys.exit(0 if abs(w - g) <= 1e-6 * w else 1)' "$want" "$got"; then
    echo "ok   $name: job_distance.py $got m, the run's summary $want m"
  else
    echo "FAIL $name: job_distance.py $got m, the run's summary $want m"; failures=$((failures + 1))
  fi
}
check ramp_down                                   # 30 -> 28 m/s from 0.3 s, held to 3 s: 86.6 m
check ramp_up frame.speed_m_per_s=28 frame.accel_m_per_s2=1 frame.end_speed_m_per_s=30
check ramp_cut integrator.t_end_s=1.2 frame.ramp_start_s=0.5   # ends inside the ramp
exit $((failures > 0))
