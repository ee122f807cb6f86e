#!/usr/bin/env bash
# Foothold quick start: install what is missing, build footholdd and the foothold CLI, start the
# daemon on the embedded default database under a state directory, register the default
# surface (the thesis room), build the default K-step map unless it is already there, print a
# few plans through the CLI, draw pictures of plans and maps into the state directory, and stop
# the daemon cleanly. Run it twice: the second run reuses the stored maps.
#
#   FOOTHOLD_STATE_DIR  state directory (database, logs)        [<repo>/.state]
#   FOOTHOLD_BUILD_DIR  build directory                         [<repo>/build]
#   FOOTHOLD_JOBS       parallel build jobs                     [2]
#   FOOTHOLD_LISTEN     address for the daemon (port 0: any)    [127.0.0.1:0]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${FOOTHOLD_BUILD_DIR:-$root/build}
state=${FOOTHOLD_STATE_DIR:-$root/.state}
jobs=${FOOTHOLD_JOBS:-2}
listen=${FOOTHOLD_LISTEN:-127.0.0.1:0}

surface_file=$root/deploy/surfaces/thesis-room.json
map=thesis-room-kstep
# The default map: ds 0.25 m, deviation limit 15 deg, goal disc of radius 0.5 m at (8.5, 1.0),
# in the free corridor right of the obstacle.
map_args=(--kind kstep --surface thesis-room --ds 0.25 --theta-max 15 --goal 8.5,1.0,0.5)

say() { printf '\n== %s\n' "$*"; }

say "dependencies"
"$root/deploy/install-deps.sh"

say "build ($build, -j$jobs)"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$jobs" --target footholdd foothold
footholdd=$build/bin/footholdd
foothold=$build/bin/foothold

mkdir -p "$state"
db=$state/foothold.db
log=$state/footholdd.log
addr_file=$state/footholdd.addr
rm -f "$addr_file"

say "start footholdd (database $db, log $log)"
"$footholdd" --db "$db" --listen "$listen" --port-file "$addr_file" >/dev/null 2>>"$log" &
daemon=$!
stop_daemon() {
  if kill -0 "$daemon" 2>/dev/null; then
    kill -TERM "$daemon"
    wait "$daemon" || true
  fi
}
trap stop_daemon EXIT

for _ in $(seq 1 200); do
  [ -s "$addr_file" ] && break
  if ! kill -0 "$daemon" 2>/dev/null; then
    echo "footholdd did not start; its log says:" >&2
    tail -n 5 "$log" >&2
    exit 1
  fi
  sleep 0.05
done
[ -s "$addr_file" ] || { echo "footholdd did not report its address" >&2; exit 1; }
export FOOTHOLD_SERVER
FOOTHOLD_SERVER=$(cat "$addr_file")
"$foothold" health

say "surface"
"$foothold" surfaces add "$surface_file"

say "map $map"
if "$foothold" maps show "$map" --json 2>/dev/null | grep -q '"state":"ready"'; then
  echo "map '$map' is already in $db; reusing it (no rebuild):"
  "$foothold" maps show "$map"
else
  "$foothold" maps build "${map_args[@]}" --name "$map"
fi

say "plans"
echo "\$ foothold plan --map $map --start 1,1 --direction 1,0.3"
"$foothold" plan --map "$map" --start 1,1 --direction 1,0.3
echo "\$ foothold plan --map $map --start 1,4.5 --direction 0.3,-1"
"$foothold" plan --map "$map" --start 1,4.5 --direction 0.3,-1
echo "\$ foothold plan --map $map --start 6,4.5 --direction -1,0.2 --json"
"$foothold" plan --map "$map" --start 6,4.5 --direction -1,0.2 --json
echo "\$ foothold plan-batch --map $map   (JSON lines in, JSON lines out)"
printf '%s\n' \
  '{"id":"q1","start":[2,0.5],"direction":[1,1]}' \
  '{"id":"q2","start":[9.5,4.5],"direction":[-1,-0.1]}' \
  '{"id":"q3","start":[3,2.5],"direction":[0,1]}' |
  "$foothold" plan-batch --map "$map"

say "pictures (in $state)"
# A K-step plan and the map it was made on (SVG pictures and self-contained HTML pages).
"$foothold" plan --map "$map" --start 1,1 --direction 1,0.3 \
  --svg "$state/kstep-plan.svg" --html "$state/kstep-plan.html" | tail -n 2
"$foothold" maps render "$map" --svg "$state/kstep-map.svg" --html "$state/kstep-map.html"
# A recovery plan: skeleton5 gets up from prone on flat ground (the map builds in a few seconds
# the first time): a strip of key frames and a page that animates every waypoint.
if ! "$foothold" maps show getup --json 2>/dev/null | grep -q '"state":"ready"'; then
  "$foothold" maps build --kind recovery --robot skeleton5 --surface flat --step 0.3 --name getup
fi
# The same plan replayed in MuJoCo inside footholdd: does the robot stand, and how far did it
# stray? The page shows the simulated robot beside the planned one.
echo "\$ foothold plan --map getup --start prone --simulate"
"$foothold" --timeout 120 plan --map getup --start prone --simulate \
  --svg "$state/getup.svg" --html "$state/getup.html" | grep -E "in MuJoCo|^wrote"

say "stop footholdd"
stop_daemon
trap - EXIT
tail -n 2 "$log"
echo
echo "Done. State is in $state; run again to reuse the map, or: $footholdd --db $db"
