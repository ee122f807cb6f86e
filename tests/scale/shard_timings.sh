#!/bin/bash
# The sharded-build timings of docs/scale-out.md (not run by ctest): one process, then 2 and 4
# shards run at once as separate processes, each followed by its merge; wall, user and system
# seconds from /usr/bin/time, and whether the merged maps equal the one-process map.
# usage: tests/scale/shard_timings.sh [STEP] [SURFACE]   (from the repository root, in a scratch dir)
set -eu
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
D=$ROOT/deploy; B=$ROOT/build/bin/foothold-build
R="recovery --urdf $D/robots/skeleton5.urdf --contacts $D/robots/skeleton5.contacts.json --surface $D/surfaces/${2:-flat}.json --step ${1:-0.1} --name getup --quiet"
T="/usr/bin/time -f %e,%U,%S"
echo "one: $( { $T $B $R --out one.fhm >/dev/null; } 2>&1 )"
for n in 2 4; do
  start=$(date +%s.%N)
  for ((i = 0; i < n; i++)); do ( { $T $B $R --shard $i/$n --out s$i-$n.fhs >/dev/null; } 2> t$i-$n.txt ) & done
  wait
  end=$(date +%s.%N)
  echo "shards $n wall $(echo "$end - $start" | bc) per-shard(wall,user,sys): $(cat t*-$n.txt | tr '\n' ' ')"
  echo "merge $n: $( { $T $B merge s*-$n.fhs --out m$n.fhm --quiet >/dev/null; } 2>&1 )"
done
python3 - <<'PY'
import struct
def blob(p):
    b = open(p, 'rb').read(); h = struct.unpack('<Q', b[15:23])[0]; return b[23 + h:-72]
o = blob('one.fhm')
print("merged maps identical to one process:", blob('m2.fhm') == o, blob('m4.fhm') == o, len(o), "bytes")
PY
uptime
