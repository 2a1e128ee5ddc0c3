#!/usr/bin/env bash
# The library measurement of docs/formats.md: converts the largest shared OBJ
# (ogre.obj) to glb, glTF, binary and ASCII PLY with assimp's command-line
# tool, then times assimp and tinygltf on them and on every glTF 2.0 and PLY
# file of assimp-testmodels (load or refuse). Usage: bench/formats/measure.sh [OUTDIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-/tmp/clraster-formats}
models=/usr/share/assimp/models
mkdir -p "$out"
g++ -O2 -std=c++20 -o "$out/mesh_libraries" "$here/mesh_libraries.cpp" -I/usr/include/stb -lassimp -lstb
obj="$here/../../../shared/models/ogre.obj"
assimp export "$obj" "$out/ogre.glb" -fglb2 >/dev/null
assimp export "$obj" "$out/ogre.gltf" -fgltf2 >/dev/null
assimp export "$obj" "$out/ogre.ply" -fplyb >/dev/null
assimp export "$obj" "$out/ogre_ascii.ply" -fply >/dev/null
"$out/mesh_libraries" "$obj" "$out/ogre.glb" "$out/ogre.gltf" "$out/ogre.ply" "$out/ogre_ascii.ply"
find "$models/glTF2" "$models/PLY" "$models/invalid" \( -name '*.gltf' -o -name '*.glb' -o -name '*.ply' \) |
  sort | xargs "$out/mesh_libraries" | sed "s|$models/||"
