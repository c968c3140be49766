#!/usr/bin/env bash
# make_combined_figures.sh: the pictures of docs/sonar.md "Pictures" (the seed paper's
# Figs. 17 and 18: the combined model above and below the water), made by Waterline
# itself: `waterline-cli simulate` a jetty mission with sonar, `waterline-cli reconstruct
# --mode combined`, and the GUI (`waterline RESULT_DIR`, our Qt6 VTK viewport under Xvfb)
# renders the result in a side view, where the band at the waterline shows.
#
# Usage: docs/figures/make_combined_figures.sh BUILD_DIR [MISSION_DIR]
#   BUILD_DIR    a built tree holding bin/waterline and bin/waterline-cli
#   MISSION_DIR  the mission; default: `waterline-cli simulate --scene jetty --duration 60
#                --seed 1` (sonar on by default), simulated into WORK_DIR/jetty60 on first use
# Environment (all optional):
#   WORK_DIR  scratch folder for the mission and the result (default BUILD_DIR/figures-combined);
#             the result keeps its stage cache, so a second run only re-renders
#   OUT_DIR   where the PNGs go (default: the folder of this script, docs/figures)
#   WINDOW    window size of the renders (default 1200x600: the PNGs stay under 400 KB)
#   MESHER    poisson (default) or bpa
# Needs xvfb-run (Debian package xvfb) unless DISPLAY is set and NO_XVFB=1.
#
# Writes OUT_DIR/combined_jetty_mesh_source.png (the mesh, vertices by source: sonar red,
# LiDAR blue), combined_jetty_occupancy.png (the occupancy grid by probability, blue low,
# red high) and combined_jetty_occupancy_source.png (the same voxels by source, amber where
# both grids held the voxel occupied), all from the same side camera (framed on the
# occupied voxels), and WORK_DIR/report.json (the run they show).
set -euo pipefail

name=make_combined_figures default_work=figures-combined default_window=1200x600
source "$(dirname "$0")/figure_common.sh"
mesher=${MESHER:-poisson}

if [[ $# -eq 2 ]]; then
  mission=$(cd "$2" && pwd)
else
  mission=$work/jetty60
  if [[ ! -f $mission/mission.json ]]; then
    step "simulating the 60 s jetty with sonar into $mission"
    "$cli" simulate --scene jetty --duration 60 --seed 1 --out "$mission"
  fi
fi

step "reconstruct --mode combined --mesher $mesher"
"$cli" reconstruct "$mission" --out "$result" --mode combined --mesher "$mesher"
cp "$result/report.json" "$work/report.json"

# The simulated kayak's LiDAR is mounted upside down, so the map's z points down.
render() { shoot "$1" --view side --z-down "${@:2}"; }

render combined_jetty_mesh_source.png --layers mesh --colour-by-source
render combined_jetty_occupancy.png --layers occupancy
render combined_jetty_occupancy_source.png --layers occupancy --colour-by-source
step "done: three figures in $out (total $(( $(date +%s) - start )) s)"
