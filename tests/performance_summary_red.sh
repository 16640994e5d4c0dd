#!/usr/bin/env bash
# ctest performance_summary_red: bench/performance_summary.py check must pass on a copy of
# docs/performance.md, fail (1) when a block it reads gives another figure and the table was not
# written again, and fail (2, naming the block) when a block it needs is gone.
#   performance_summary_red.sh SOURCE_DIR SCRATCH
set -uo pipefail
src=$1
scratch=$2
python=/usr/bin/python3
mkdir -p "$scratch"
doc=$scratch/performance.md
summary=$src/bench/performance_summary.py
fails=0
cp "$src/docs/performance.md" "$doc"
"$python" "$summary" check "$doc" || { echo "FAIL: the unedited copy does not pass"; exit 1; }
expect() {  # CODE WHAT PATTERN
  "$python" "$summary" check "$doc" 2> "$scratch/err.txt"
  local rc=$?
  if [[ $rc -ne $1 ]]; then echo "FAIL: $2: exit $rc, not $1: $(cat "$scratch/err.txt")"; fails=1
  elif ! grep -q "$3" "$scratch/err.txt"; then echo "FAIL: $2: another message: $(cat "$scratch/err.txt")"; fails=1
  else echo "red as it must be: $2 ($(head -1 "$scratch/err.txt"))"; fi
}
# A re-measured lanes block: the widest lanes' ratio of the first campaign changes.
"$python" - "$doc" <<'PY'
import re, sys
p = sys.argv[1]
t = open(p).read()
b = t.index("<!-- begin lanes_throughput.sh -->")
e = t.index("<!-- end lanes_throughput.sh", b)
body = re.sub(r"(\s)(\d+\.\d+)x\n", lambda m: f"{m.group(1)}{float(m.group(2)) + 2:.2f}x\n", t[b:e], count=3)
open(p, "w").write(t[:b] + body + t[e:])
PY
expect 1 "a lanes_throughput block re-measured, the table not written again" "not what the measurement blocks give"
"$python" "$summary" write "$doc" && "$python" "$summary" check "$doc" || { echo "FAIL: write does not fix it"; fails=1; }
# A block the table reads is gone.
"$python" - "$doc" <<'PY'
import re, sys
p = sys.argv[1]
t = open(p).read()
t = re.sub(r"<!-- begin campaign_scaling\.sh -->.*?<!-- end campaign_scaling\.sh[^>]*-->", "", t, flags=re.S)
open(p, "w").write(t)
PY
expect 2 "the campaign_scaling.sh block gone" "campaign_scaling.sh"
exit $fails
