#!/usr/bin/env bash
# `railflex fatigue` on a sequence of records (docs/fatigue.md, "A sequence of records"): the demonstration
# body's channels as a "loaded" record and a scaled copy as an "empty" one, each through its own load map
# (the empty one without the lateral load, its vertical loads on half the FE load) and its own copy of the
# stresses (rows in reverse order), counted as one history:
#  - one record given alone: the files of today's consumer, bit for bit (sha256 of the files written by the
#    consumer before sequences existed, main 66e6ac0), in either order of the options;
#  - the sequence against the independent Python path (independent_sequence.py) at the hot spots and others;
#  - life in repeats of the sequence and km of its total distance; [A, A] = twice A per repeat, the same km;
#  - bad input: records on different meshes or node sets, other counting options or S-N curves, a missing
#    log, usage errors: exit 2 and a message with the file, the key or node, what was expected and found.
. "$(dirname "$0")/../support/script_env.sh"
pass() { echo "ok   $*"; }
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
close() { # close NAME MEASURED REFERENCE REL_TOL
  if python3 -c "import sys; m,r,t=map(float,sys.argv[1:4]); sys.exit(0 if abs(m-r)<=t*abs(r) else 1)" "$2" "$3" "$4"; then
    pass "$1: measured $2 reference $3 (rel tol $4)"
  else
    fail "$1: measured $2 reference $3 (rel tol $4)"
  fi
}
col() { # col FILE NODE COLUMN_NAME
  python3 - "$@" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    if r["node_id"] == sys.argv[2]:
        print(r[sys.argv[3]])
PY
}

python3 "$root/cases/demo/fatigue/make_demo.py" "$work/case" --seconds 30 >/dev/null || { echo "FAIL demo generation"; exit 1; }
c="$work/case"
fat() { "$railflex" fatigue "$@"; }

# 1. one record alone: today's files, bit for bit (the digests of main 66e6ac0's consumer on these inputs)
fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --out "$work/one" >/dev/null
fat --channels "$c/channels.csv" --out "$work/one_b" --loadmap "$c/loadmap.toml" --stresses "$c/stresses.csv" >/dev/null
while read -r digest file; do
  got=$(sha256sum "$work/one/$file" | cut -d' ' -f1)
  [ "$got" = "$digest" ] && pass "one record: $file is today's, bit for bit (sha256 ${digest:0:12}...)" \
    || fail "one record: $file differs from today's consumer (sha256 $got, expected $digest)"
  cmp -s "$work/one/$file" "$work/one_b/$file" && pass "one record, options in another order: $file identical" \
    || fail "one record, options in another order: $file differs"
done <<'EOF'
b349314113cbec1f8da6ce44eeae739f6a2f5f68ffb4dda3049b5b7a92b0486d fatigue_nodes.csv
e5d45f94b6ec48efda079f4498f22df11ebb2ba5a1ccf3d80161f984590fe638 fatigue_hotspots.csv
EOF
grep -q '"records"' "$work/one/fatigue_summary.json" && fail "one record: the summary lists records" \
  || pass "one record: the summary has today's keys (no records list)"

# the "empty" record: cp forces a quarter about a lower mean, no lateral load in its map, its vertical loads
# on half the FE load (the stress per newton doubled), its stress rows reversed, a route sample of 400 m
python3 - "$c" "$work" <<'PY'
import sys
c, w = sys.argv[1:3]
rows = open(c + "/channels.csv").read().splitlines()
out = [rows[0]]
for r in rows[1:4001]:
    t, z1, z2, y, a = r.split(",")
    out.append(",".join([t, "%.6f" % (0.25 * float(z1) - 2e4), "%.6f" % (0.25 * float(z2) - 2e4), y, a]))
open(w + "/empty.csv", "w").write("\n".join(out) + "\n")
m = open(c + "/loadmap.toml").read()
i = m.index('[[load]]\nchannel = "cp1.force.y"')
j = m.index("[[sn]]")
m = (m[:i] + m[j:]).replace("p_fea = 100.0", "p_fea = 50.0").replace("route_sample_m = 600.0", "route_sample_m = 400.0")
open(w + "/empty.toml", "w").write(m)
lines = open(c + "/stresses.csv").read().splitlines()
head = [l for l in lines if l.startswith("#") or l.startswith("node_id")]
body = [l for l in lines if not (l.startswith("#") or l.startswith("node_id"))]
open(w + "/empty_stresses.csv", "w").write("\n".join(head + body[::-1]) + "\n")
PY
grep -q 'route_sample_m = 400.0' "$work/empty.toml" && ! grep -q cp1.force.y "$work/empty.toml" \
  && pass "the empty record's load map: 400 m, no lateral load" || fail "the empty record's load map was not made"

# 2. the sequence, loaded then empty, against the independent path
fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" \
    --stresses "$work/empty_stresses.csv" --loadmap "$work/empty.toml" --channels "$work/empty.csv" \
    --out "$work/seq" > "$work/seq.txt"
rc=$?
[ $rc -eq 0 ] && pass "sequence of two records exits 0: $(head -1 "$work/seq.txt" | head -c 200)" || fail "sequence exit code $rc"
fat --stresses "$work/empty_stresses.csv" --loadmap "$work/empty.toml" --channels "$work/empty.csv" --out "$work/empty_alone" >/dev/null
worst=$(python3 -c "
import csv; r=list(csv.DictReader(open('$work/seq/fatigue_hotspots.csv'))); print(' '.join(x['node_id'] for x in r[:3]))")
nodes="$worst 1 200 617"
python3 "$root/tests/fatigue/independent_sequence.py" "$c/stresses.csv" "$c/loadmap.toml" "$c/channels.csv" \
  "$work/empty_stresses.csv" "$work/empty.toml" "$work/empty.csv" -- $nodes > "$work/independent.txt" \
  || fail "independent path failed"
# tolerance 1e-6 relative: the results file prints 9 significant digits; the two paths differ otherwise only
# by the rounding order of the superposition
while read -r node d_seq d_loaded d_empty; do
  close "node $node: damage per repeat of the sequence vs the independent path" "$(col "$work/seq/fatigue_nodes.csv" "$node" damage)" "$d_seq" 1e-6
done < "$work/independent.txt"
w=$(echo $worst | cut -d' ' -f1)
close "node $w: life_km = life_repeats x (0.6 + 0.4) km" "$(col "$work/seq/fatigue_nodes.csv" "$w" life_km)" \
  "$(python3 -c "print(1.0 * $(col "$work/seq/fatigue_nodes.csv" "$w" life_repeats))")" 1e-8
python3 - "$work/seq/fatigue_summary.json" <<'PY' && pass "summary: sequence_m 1000, two records with their own load maps" || fail "summary of the sequence"
import json, sys
s = json.load(open(sys.argv[1]))
r = s["records"]
assert s["sequence_m"] == 1000 and s["route_sample_m"] == 1000 and len(r) == 2, s
assert r[0]["route_sample_m"] == 600 and r[1]["route_sample_m"] == 400
assert len(r[0]["loads"]) == 3 and len(r[1]["loads"]) == 2 and r[1]["samples"] == 4000
assert s["samples"] == 10000
PY
python3 - "$work/seq/fatigue_nodes.csv" "$work/one/fatigue_nodes.csv" "$work/empty_alone/fatigue_nodes.csv" <<'PY' > "$work/gag.txt"
import csv, sys
def dmg(p): return {r["node_id"]: float(r["damage"]) for r in csv.DictReader(open(p))}
seq, a, b = (dmg(p) for p in sys.argv[1:4])
n = max(seq, key=seq.get)
print(n, seq[n], a[n] + b[n], sum(1 for k in seq if seq[k] < a[k] + b[k] - 1e-9 * (a[k] + b[k])))
PY
read -r gn gs gm gbelow < "$work/gag.txt"
pass "worst node $gn: one history $gs per repeat, Miner sum of the records alone $gm ($(python3 -c "print('%+.1f %%' % (100 * ($gs / $gm - 1)))") from the ground-air-ground cycle and the junctions; $gbelow nodes below their Miner sum)"
grep -q ',cp1.force.z@1$' "$work/seq/fatigue_nodes.csv" && pass "dominant channels name their record (cp1.force.z@1)" \
  || fail "no record in the dominant channels"

# 3. [A, A]: twice A's damage per repeat, the same life in km (twice the distance)
fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --channels "$c/channels.csv" \
    --out "$work/twice" >/dev/null
w1=$(echo $worst | cut -d' ' -f1)
close "[A, A]: damage at node $w1 vs 2 x A's" "$(col "$work/twice/fatigue_nodes.csv" "$w1" damage)" \
  "$(python3 -c "print(2 * $(col "$work/one/fatigue_nodes.csv" "$w1" damage))")" 2e-9
close "[A, A]: life_km at node $w1 vs A's" "$(col "$work/twice/fatigue_nodes.csv" "$w1" life_km)" \
  "$(col "$work/one/fatigue_nodes.csv" "$w1" life_km)" 2e-9

# 4. bad input, nothing counted: exit 2, the file, the key or node, what was expected, what was found
seq2() { fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" \
    --stresses "${1:-$c/stresses.csv}" --loadmap "${2:-$c/loadmap.toml}" --channels "${3:-$work/empty.csv}" --out "$work/bad"; }
sed 's/^\(814\),\(bottom\)/\1,top/;t;s/^\(814\),top/\1,bottom/' "$c/stresses.csv" | grep -v '^814,' > "$work/fewer.csv"
expect "records on different meshes (two points fewer)" 2 "fewer.csv (record 2): result points expected 1830 as in record 1's" -- seq2 "$work/fewer.csv"
sed 's/^814,/99814,/' "$c/stresses.csv" > "$work/renumbered.csv"
expect "records on different node sets (node 814 renumbered)" 2 "renumbered.csv (record 2): node 814 top: expected (it is in record 1's" -- seq2 "$work/renumbered.csv"
python3 - "$c/stresses.csv" "$work/moved.csv" <<'PY'
import sys
out = []
for l in open(sys.argv[1]):
    f = l.split(",")
    if f[0] == "814":
        f[2] = "%.6f" % (float(f[2]) + 0.01)
    out.append(",".join(f))
open(sys.argv[2], "w").write("".join(out))
PY
expect "a node moved by 10 mm" 2 "moved.csv (record 2): node 814 top: coordinates expected (4.8, 0, 0) m as in record 1's" -- seq2 "$work/moved.csv"
sed 's/,sill_end,/,sill_end2,/' "$c/stresses.csv" > "$work/sets.csv"
sed 's/element_set = "sill_end"/element_set = "sill_end2"/' "$c/loadmap.toml" > "$work/sets.toml"
expect "another element set at a node" 2 "element_set expected 'sill_end' as in record 1's" -- seq2 "$work/sets.csv" "$work/sets.toml"
sed 's/criterion = "abs_max_principal"/criterion = "von_mises"/' "$work/empty.toml" > "$work/crit.toml"
expect "another criterion" 2 "crit.toml (record 2): [fatigue] criterion: expected \"abs_max_principal\" (record 1's" -- seq2 "" "$work/crit.toml"
sed 's/curve = "EN1993:71"/curve = "EN1993:63"/' "$work/empty.toml" > "$work/sn.toml"
expect "another S-N curve" 2 "[[sn]] element_set = \"sill_end\" (node" -- seq2 "" "$work/sn.toml"
expect "a missing log" 2 "record 2: --log $work/none/run.lcmlog: cannot read: No such file or directory" -- \
  fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --log "$work/none/run.lcmlog" --out "$work/bad"
expect "a missing stress file" 2 "record 2: --stresses $work/none.csv: cannot read" -- seq2 "$work/none.csv"
expect "a sequence without --out" 2 "needs --out DIR" -- \
  fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --channels "$c/channels.csv"
expect "a sequence with --lcm" 2 "takes no --lcm" -- \
  fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --channels "$c/channels.csv" --lcm memq:// --out "$work/bad"
expect "a --loadmap after the last record" 2 "--loadmap after the last --log/--channels belongs to no record" -- \
  fat --stresses "$c/stresses.csv" --loadmap "$c/loadmap.toml" --channels "$c/channels.csv" --channels "$c/channels.csv" --loadmap "$c/loadmap.toml" --out "$work/bad"
sed 's/channel = "cp2.force.z"/channel = "cp2.force.zz"/' "$work/empty.toml" > "$work/chan.toml"
expect "the second record's load map names a channel its stream lacks" 2 "chan.toml:" -- seq2 "$work/empty_stresses.csv" "$work/chan.toml"
grep -q "record 2 of 2 (channels $work/empty.csv): $work/chan.toml:.*load channel 'cp2.force.zz' is not in the stream" "$work/err.txt" \
  && pass "  ... the record, the file, line and channel named" || fail "  ... message: $(head -c 300 "$work/err.txt")"
[ ! -e "$work/bad/fatigue_nodes.csv" ] && pass "no life written by any refused sequence" || fail "a refused sequence wrote a life"
# a record that does not complete ends the sequence: no life, exit 3, the record named
head -c 200000 "$work/empty.csv" > "$work/cut.csv"
expect "the second record cut mid-line: no life" 3 "INCOMPLETE" -- seq2 "$work/empty_stresses.csv" "$work/empty.toml" "$work/cut.csv"
[ ! -e "$work/bad/fatigue_nodes.csv" ] && pass "no life from a sequence whose record did not complete" || fail "an incomplete sequence wrote a life"

echo "$failures failures"
[ "$failures" -eq 0 ]
