#!/usr/bin/env bash
# The library measurement of docs/formats.md: converts the largest shared OBJ
# (ogre.obj) to glb, glTF, binary and ASCII PLY with assimp's command-line
# tool, then times assimp and tinygltf on them (and clraster's load_mesh, when
# build/ holds the library) and on every glTF 2.0 and PLY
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
# clraster's load_mesh on the same files (needs the build in build/).
root="$here/../.."
if [ -e "$root/build/host/libclraster.so" ]; then
  g++ -O2 -std=c++20 -I "$root/host" -I "$root/include" -I "$root/kernels" "$here/load_mesh_time.cpp" \
    -L "$root/build/host" -lclraster -Wl,-rpath,"$root/build/host" -o "$out/load_mesh_time"
  "$out/load_mesh_time" "$obj" "$out/ogre.glb" "$out/ogre.gltf" "$out/ogre.ply" "$out/ogre_ascii.ply"
fi
find "$models/glTF2" "$models/PLY" "$models/invalid" \( -name '*.gltf' -o -name '*.glb' -o -name '*.ply' \) |
  sort | xargs "$out/mesh_libraries" | sed "s|$models/||"
