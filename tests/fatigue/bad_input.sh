#!/usr/bin/env bash
# Bad input to `railflex fatigue` gets a clear error and a non-zero exit: each case changes one thing
# in the demonstration inputs and expects the exit code and a phrase of the message.
. "$(dirname "$0")/../support/script_env.sh"
python3 "$root/cases/demo/fatigue/make_demo.py" "$work/case" --seconds 5 >/dev/null || exit 1
c="$work/case"

run() { "$railflex" fatigue --stresses "${1:-$c/stresses.csv}" --loadmap "${2:-$c/loadmap.toml}" --channels "${3:-$c/channels.csv}" --out "$work/out"; }

sed 's/^route_sample_m/rout_sample_m/' "$c/loadmap.toml" > "$work/typo.toml"
expect "unknown key with a suggestion" 2 "did you mean 'route_sample_m'" -- run "" "$work/typo.toml"
sed 's/load_case = "cp1_lateral"/load_case = "cp1_longitudinal"/' "$c/loadmap.toml" > "$work/case.toml"
expect "load case without stresses" 2 "load case 'cp1_longitudinal' (channel 'cp1.force.y') has no stresses" -- run "" "$work/case.toml"
python3 - "$c/loadmap.toml" "$work/nosn.toml" <<'PY'
import sys
t = open(sys.argv[1]).read()
i = t.index('element_set = "*"')
open(sys.argv[2], "w").write(t[:t.rindex("[[sn]]", 0, i)])
PY
expect "element set without an S-N curve" 2 "has no S-N curve" -- run "" "$work/nosn.toml"
sed '0,/unit = "kN"/s//unit = "kN*m"/' "$c/loadmap.toml" > "$work/unit.toml"
expect "units that do not match" 2 "units do not match" -- run "" "$work/unit.toml"
sed 's/channel = "cp1.force.y"/channel = "cp1.force.yy"/' "$c/loadmap.toml" > "$work/chan.toml"
expect "channel not in the stream" 2 "nearest: 'cp1.force.y'" -- run "" "$work/chan.toml"
sed 's/curve = "EN1993:80"/curve = "EN1993:81"/' "$c/loadmap.toml" > "$work/curve.toml"
expect "unknown detail category" 2 "detail category expected" -- run "" "$work/curve.toml"
sed 's/curve = "EN1993:80"/curve = "EN1993:80"\nmean_stress = "goodman"/' "$c/loadmap.toml" > "$work/mean.toml"
expect "mean-stress correction without the ultimate strength" 2 "missing key 'ultimate_MPa'" -- run "" "$work/mean.toml"
sed 's/curve = "EN1993:80"/curve = "user"\nref_range_MPa = 80\nref_cycles = 2e6\nslopes = [3, 5]\nknee_cycles = [5e6, 1e7]/' "$c/loadmap.toml" > "$work/knees.toml"
expect "user curve with a knee too many" 2 "one knee_cycles fewer" -- run "" "$work/knees.toml"
awk -F, 'NR==300{$3="nan"}1' OFS=, "$c/channels.csv" > "$work/nan.csv"
expect "NaN in a channel: no life" 3 "load channel 'cp2.force.z' is nan at t = 1.49" -- run "" "" "$work/nan.csv"
head -c 20000 "$c/channels.csv" > "$work/cut.csv"
expect "channels file cut mid-line: no life" 3 "INCOMPLETE" -- run "" "" "$work/cut.csv"
grep -v '^814,bottom,.*cp2_vertical' "$c/stresses.csv" > "$work/hole.csv"
expect "node missing a load case" 2 "node 814 bottom has no stresses for load case 'cp2_vertical'" -- run "$work/hole.csv"
sed '/^814,bottom,/s/,sill_end,0,0,1,/,sill_end,0,1,0,/' "$c/stresses.csv" > "$work/normal.csv"
expect "shell normal that does not fit the stresses" 2 "node 814 bottom, load case 'cp1_vertical': the stress has a traction" -- run "$work/normal.csv"
printf "1\n2\nabc\n" > "$work/sig.txt"
expect "signal with a bad line" 2 "sig.txt:3: expected one finite number per line" -- "$railflex" fatigue damage --in "$work/sig.txt" --sn EN1993:71
expect "unknown Miner rule" 2 "expected curve, elementary, original or haibach" -- "$railflex" fatigue damage --in "$work/sig.txt" --sn EN1993:71 --miner modified
# two sources are a sequence of two records (docs/fatigue.md "A sequence of records"), which needs its own folder
expect "two channel sources at once without --out" 2 "a sequence of 2 records needs --out DIR" -- "$railflex" fatigue --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --log x.lcmlog
expect "a live stream and a log at once" 2 "exactly one of --channels, --log, --lcm" -- "$railflex" fatigue --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --lcm memq:// --log x.lcmlog
expect "an unknown option" 2 "did you mean '--threads'?" -- "$railflex" fatigue --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --thread 2
expect "a log that is not there" 2 "no-such.lcmlog" -- "$railflex" fatigue --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --log "$work/no-such.lcmlog"

echo "$failures failures"
[ $failures -eq 0 ]
