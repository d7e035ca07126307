#!/usr/bin/env bash
# demo.sh - the main job for now: a sample mesh to an SVG picture coloured by
# element quality, and its quality figures as JSON. Later issues make this a
# real remesh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/demo
mkdir -p "$out"
rmk=build/host/rmk
in=data/square_hole.msh
"$rmk" convert "$in" "$out/square_hole.svg"
"$rmk" convert "$in" "$out/square_hole.vtk"
echo "picture: $out/square_hole.svg (and $out/square_hole.vtk for ParaView)"
echo "quality of $in:"
"$rmk" quality "$in"
