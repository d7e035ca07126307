#!/usr/bin/env bash
# demo.sh - the main job: remesh a mesh to a size field that jumps 50x
# across a thin curved band, with pictures and quality figures.
#
#   1. input: a uniform mesh of [-1,1]^2 (edge 0.025, ~15k triangles) with a
#      node field h0 = 0.004 within 0.015 of the circle r = 0.6, 0.2
#      elsewhere (tools/gen_demo.py, Python 3 standard library)
#   2. rmk gradlimit -g 0.3: the limited size h (|grad h| <= 0.3)
#   3. rmk remesh -g 0.3: the new mesh (it limits h0 the same way itself)
#
# Writes into build/demo/: input.svg and remeshed.svg (quality colours),
# h0.svg, h.svg and remeshed_h.svg (sizes, log colour scale), the meshes
# (.msh; remeshed.vtk for ParaView). Prints the quality JSON of the old and
# the new mesh, and the JSON summaries of gradlimit and remesh.
#
# Without python3 it falls back to data/square_hole.msh and its gentle h0.
set -euo pipefail
cd "$(dirname "$0")/.."
out=build/demo
mkdir -p "$out"
rmk=build/host/rmk
in=$out/input.msh
t0=$(date +%s.%N)

if command -v python3 >/dev/null 2>&1; then
    python3 tools/gen_demo.py "$in"
    what="uniform mesh of [-1,1]^2, h0 = 0.004 in a band around the circle r = 0.6, 0.2 elsewhere"
else
    echo "demo: python3 not found: falling back to data/square_hole.msh (a gentle h0, no jump)" >&2
    cp data/square_hole.msh "$in"
    what="data/square_hole.msh with its own h0"
fi

echo "== input: $what"
"$rmk" quality "$in"
"$rmk" svg "$in" "$out/input.svg" --title "input mesh"
"$rmk" svg "$in" "$out/h0.svg" --field h0 --log --title "h0: asked for"

echo "== gradient limiting, g = 0.3"
"$rmk" gradlimit "$in" -g 0.3 -o "$out/limited.msh"
"$rmk" svg "$out/limited.msh" "$out/h.svg" --field h --log --title "h: limited, g = 0.3"

echo "== remeshing to the limited sizes"
"$rmk" remesh "$in" -g 0.3 --quiet -o "$out/remeshed.msh"
echo "== result"
"$rmk" quality "$out/remeshed.msh"
"$rmk" svg "$out/remeshed.msh" "$out/remeshed.svg" --title "remeshed"
"$rmk" svg "$out/remeshed.msh" "$out/remeshed_h.svg" --field h --log --no-edges --title "h of the new mesh"
"$rmk" convert "$out/remeshed.msh" "$out/remeshed.vtk"

t1=$(date +%s.%N)
echo "pictures: $out/input.svg $out/h0.svg $out/h.svg $out/remeshed.svg $out/remeshed_h.svg"
echo "meshes:   $in $out/limited.msh $out/remeshed.msh ($out/remeshed.vtk for ParaView)"
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "demo: %.1f s\n", b - a }'
