#!/usr/bin/env bash
# The main job: installs what is missing, builds tinoc and the simulator,
# compiles the thesis's office KB for goal Room12 (plan, validation, Colbert
# listing, FOE), draws the plan and the two-door FOE, checks the simulated
# Pioneer with tino-drive, then runs the generated controller for Room12 on it
# (tino-robot: executor, fuzzy behaviors, Pioneer link) with Door4 closed, so
# that the plan takes its long branch through Door8. Last, a building that is
# not the thesis's: Tino is installed into out/prefix, and examples/lab (a
# user's own map, KB and behavior) is built against it with find_package and
# run on tino-sim. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh

cmake -S . -B build-demo -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DTINO_BENCHMARKS=OFF >/dev/null
cmake --build build-demo -j "${TINO_JOBS:-2}" --target tinoc tino-sim tino-drive tino-patrol tino-robot tino-stereo tino_stereo_calib
tinoc=build-demo/compiler/driver/tinoc
mkdir -p out

echo
echo "== tinoc kb/office.kb --goal Room12 (thesis section 8.1.4) =="
"$tinoc" kb/office.kb --goal Room12 --validate --emit colbert,plan-dot -o out/office \
  --dot out/office/foe.dot --json out/office/foe.json --stats
echo
echo "== the Colbert listing =="
cat out/office/office.colbert
dot -Tsvg out/office/office_Room12.plan.dot -o out/office/plan-Room12.svg

echo
echo "== the FOE of the two-door example (section 6.4.2, Fig. 6.3) =="
"$tinoc" kb/two-doors.kb --weak -o out/two-doors --dot out/two-doors/foe.dot --stats | grep -E "^(states|edges)"
dot -Tsvg out/two-doors/foe.dot -o out/two-doors/foe.svg

echo
echo "== PATROL (section 8.2) on the generated plans, in a scripted world =="
build-demo/examples/tino-patrol PATROL --rounds 1 --all-doors-open || true

echo
# Starts tino-sim on a free port with the given map and options; sets $sim and $port.
start_sim() {
  local log=$1 map=$2
  shift 2
  stdbuf -oL build-demo/runtime/sim/tino-sim --map "$map" --port 0 "$@" > "$log" 2>&1 &
  sim=$!
  port=""
  for _ in $(seq 50); do
    port=$(grep -oE "127\.0\.0\.1:[0-9]+" "$log" | head -1 | cut -d: -f2 || true)
    [[ -n $port ]] && break
    sleep 0.1
  done
  [[ -n $port ]] || echo "tino-sim did not start; see $log"
}
stop_sim() {
  kill -INT "$sim" 2>/dev/null || true
  wait "$sim" 2>/dev/null || true
}
trap 'kill $sim 2>/dev/null || true' EXIT

echo "== the simulated Pioneer in the office (tino-sim + tino-drive) =="
start_sim out/sim.log kb/office.map --speed 4 --svg out/sim-run.svg
if [[ -n $port ]]; then
  build-demo/runtime/drive/tino-drive -r "tcp:127.0.0.1:$port" -s "vel 300; wait 3; rvel 30; wait 3; stop" || true
fi
stop_sim

echo
echo "== the generated COND_PLAN_FOR_Room12 drives the simulated robot, Door4 closed =="
start_sim out/mission.log kb/office.map --speed 10 --door Door4=closed --svg out/room12-run.svg
if [[ -n $port ]]; then
  build-demo/runtime/robot/tino-robot -r "tcp:127.0.0.1:$port" -m kb/office.map -a COND_PLAN_FOR_Room12 || true
fi
stop_sim

echo
echo "== a KB from a map: tinoc --from-map kb/office.map (the thesis's semi-automatic translation) =="
"$tinoc" --from-map kb/office.map --init Corridor1 --goal Room12 -o out/office-from-map.kb
"$tinoc" out/office-from-map.kb --map kb/office.map -o out/office-from-map

echo
echo "== your own robot: examples/lab built through the installed package, LabFront closed =="
cmake --install build-demo --prefix "$PWD/out/prefix" >/dev/null
cmake -S examples/lab -B build-demo-lab -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$PWD/out/prefix" >/dev/null
cmake --build build-demo-lab -j "${TINO_JOBS:-2}"
start_sim out/lab.log examples/lab/lab.map --speed 10 --door LabFront=closed --svg out/lab-run.svg
if [[ -n $port ]]; then
  build-demo-lab/lab-robot -r "tcp:127.0.0.1:$port" -a COND_PLAN_FOR_Docked || true
fi
stop_sim

echo
echo "written: out/office/ (activities, plans JSON, Colbert, plan DOT/SVG, FOE DOT/JSON),"
echo "         out/two-doors/foe.svg, out/sim-run.svg, out/room12-run.svg (the robot's path),"
echo "         out/office-from-map.kb, out/prefix/ (Tino installed), out/lab-run.svg (the lab robot's path)"
