#!/usr/bin/env bash
# make_figures.sh: the six figures of docs/occupancy_and_meshes.md (the seed
# paper's Figs. 13-15 and 18), made by Waterline itself: `waterline-cli reconstruct
# --mode offline` builds the occupancy grid and the meshes, the GUI (`waterline
# RESULT_DIR`, our Qt6 VTK viewport under Xvfb) renders them.
#
# Usage: docs/figures/make_figures.sh BUILD_DIR [MISSION_DIR]
#   BUILD_DIR    a built tree holding bin/waterline and bin/waterline-cli
#                (cmake --build BUILD_DIR --target waterline waterline-cli)
#   MISSION_DIR  the mission to reconstruct; default: the 180 s simulated jetty,
#                `waterline-cli simulate --scene jetty --duration 180 --seed 1 --sonar off`,
#                simulated into WORK_DIR/jetty180 on first use (same seed, same bytes)
# Environment (all optional):
#   WORK_DIR  scratch folder for the mission and the result (default BUILD_DIR/figures-work);
#             the result folder WORK_DIR/result keeps its stage cache, so a second run
#             with unchanged code and mission only re-reads it
#   OUT_DIR   where the PNGs go (default: the folder of this script, docs/figures)
#   HIGH, LOW occupied-probability thresholds (default 0.75 and 0.5). Not 0.7: that is
#             OctoMap's prob_hit, the P of a voxel hit once and never crossed, so 0.7
#             keeps every single stray water return; 0.75 needs a second net hit
#             (log-odds 2 x 0.847 - 0.405 -> P 0.78). 0.5 keeps every net-positive voxel.
#   WINDOW    window size of the renders (default 1200x780: the PNGs stay under 400 KB)
#   VIEW      camera preset iso|top|side (default iso)
#   Z_DOWN    1 (default): the map's z axis points down, as the simulated kayak's LiDAR is
#             mounted upside down (docs/sim.md) and the map frame is its first scan's;
#             0 for a map with z up
# Needs xvfb-run (Debian package xvfb) unless DISPLAY is set and NO_XVFB=1.
#
# Writes OUT_DIR/jetty_{occupancy,bpa,poisson}_{high,low}.png and, next to the result,
# WORK_DIR/reports/<figure>.json (the report.json of the run each mesh figure shows).
# How: one result folder, four runs (Poisson at LOW, Poisson at HIGH, BPA at HIGH, BPA at
# LOW); only the first runs registration, dense cloud and OctoMap fusion, the others take
# them from the stage cache and re-run the threshold export and the mesh (docs/pipeline.md).
# Each mesh is rendered right after its run. Both occupancy figures come from the LOW
# export: the low one at the GUI's threshold slider = LOW, the high one at slider = HIGH
# (the same voxels an export at HIGH holds, coloured on the same scale, so one voxel has
# one colour in both). Every render points the camera at the occupied voxels of the
# run's export, so the pictures at one threshold share one camera (the two thresholds'
# cameras differ by the few voxels between them).
# Time on the shared 2-core machine: 212 s from nothing (52 s of it the simulation, 84 s
# the first reconstruction, ~10 s per picture), 100 s when the mission and the fused grid
# are already in WORK_DIR; the last line prints the total.
set -euo pipefail

name=make_figures default_work=figures-work default_window=1200x780
source "$(dirname "$0")/figure_common.sh"
high=${HIGH:-0.75}
low=${LOW:-0.5}
view=${VIEW:-iso}
up=()
[[ ${Z_DOWN:-1} == 1 ]] && up=(--z-down)
mkdir -p "$work/reports"

if [[ $# -eq 2 ]]; then
  mission=$(cd "$2" && pwd)
else
  mission=$work/jetty180
  if [[ ! -f $mission/mission.json ]]; then
    step "simulating the 180 s jetty into $mission"
    "$cli" simulate --scene jetty --duration 180 --seed 1 --sonar off --out "$mission"
  fi
fi

render() { shoot "$1" --view "$view" "${up[@]}" "${@:2}"; }

reconstruct() {  # reconstruct MESHER THRESHOLD FIGURE
  step "reconstruct --mesher $1 --occupancy-threshold $2"
  "$cli" reconstruct "$mission" --out "$result" --mode offline --mesher "$1" --occupancy-threshold "$2"
  cp "$result/report.json" "$work/reports/$3.json"
}

reconstruct poisson "$low" jetty_poisson_low
render jetty_occupancy_low.png --layers occupancy --occupancy-threshold "$low"
render jetty_occupancy_high.png --layers occupancy --occupancy-threshold "$high"
render jetty_poisson_low.png --layers mesh
reconstruct poisson "$high" jetty_poisson_high
render jetty_poisson_high.png --layers mesh
reconstruct bpa "$high" jetty_bpa_high
render jetty_bpa_high.png --layers mesh
reconstruct bpa "$low" jetty_bpa_low
render jetty_bpa_low.png --layers mesh
step "done: six figures in $out, reports in $work/reports (total $(( $(date +%s) - start )) s)"
