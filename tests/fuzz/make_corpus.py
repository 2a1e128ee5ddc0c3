#!/usr/bin/env python3
"""Seed corpus for tests/fuzz/fuzz_scene (input format: tests/fuzz/fuzz_input.hpp).

    make_corpus.py SOURCE_DIR OUT_DIR

Seeds, each a file in OUT_DIR:
  - every scenes/**/*.json and ../shared/bench-scenes/*.json of the project,
    with each "mesh" path replaced by "mesh.obj" and a small OBJ appended
    (the benchmark meshes are far too big for a fuzzer);
  - every /usr/share/assimp/models/OBJ/*.obj and /usr/share/assimp/models/invalid/*
    (Debian's assimp-testmodels) up to 64 KiB, as the OBJ part of a minimal
    scene, with its .mtl when the OBJ names one that exists;
  - a few hand-written scenes for the less common keys (MTL materials,
    primitives, overrides of every light type, orthographic cameras).
"""
import json
import os
import re
import sys

OBJ_SEP = "\n#@obj\n"
MTL_SEP = "\n#@mtl\n"
MAX_BYTES = 64 * 1024

SMALL_OBJ = """v -1 -1 0
v 1 -1 0
v 1 1 0
v -1 1 0
vn 0 0 1
vt 0 0
vt 1 0
vt 1 1
f 1/1/1 2/2/1 3/3/1
f 1//1 3//1 4//1
f -4 -2 -1
"""

SMALL_MTL_OBJ = """mtllib mesh.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 1
usemtl red
f 1 2 3
usemtl glass
f 1 3 4
"""

SMALL_MTL = """newmtl red
Ka 0.1 0.1 0.1
Kd 0.8 0.1 0.1
Ks 0.5
Ns 64
newmtl glass
Kd 0.2 0.3 0.9
d 0.35
Tr 0.65
Ke 0 0 0
illum 2
"""

MINIMAL = {
    "format": "clraster-scene/1",
    "image": {"width": 64, "height": 48},
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
    "objects": [{"mesh": "mesh.obj"}],
}


def replace_meshes(doc):
    for o in doc.get("objects", []):
        if isinstance(o, dict) and "mesh" in o:
            o["mesh"] = "mesh.obj"
    return doc


def write(out_dir, name, json_text, obj=None, mtl=None):
    data = json_text
    if obj is not None:
        data += OBJ_SEP + obj
        if mtl is not None:
            data += MTL_SEP + mtl
    path = os.path.join(out_dir, re.sub(r"[^A-Za-z0-9_.-]", "_", name))
    with open(path, "wb") as f:
        f.write(data.encode("utf-8", "surrogateescape"))


def read_text(path):
    with open(path, "rb") as f:
        return f.read().decode("utf-8", "surrogateescape")


def main():
    src, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    scene_dirs = [os.path.join(src, "scenes"), os.path.join(src, "scenes", "lecture"),
                  os.path.join(src, "..", "shared", "bench-scenes")]
    count = 0
    for d in scene_dirs:
        if not os.path.isdir(d):
            continue
        for f in sorted(os.listdir(d)):
            if not f.endswith(".json"):
                continue
            try:
                doc = json.loads(read_text(os.path.join(d, f)))
            except ValueError:
                continue
            text = json.dumps(replace_meshes(doc), indent=1)
            write(out_dir, "scene_" + os.path.basename(d) + "_" + f, text, SMALL_OBJ)
            count += 1
    for d in ["/usr/share/assimp/models/OBJ", "/usr/share/assimp/models/invalid"]:
        if not os.path.isdir(d):
            continue
        for f in sorted(os.listdir(d)):
            p = os.path.join(d, f)
            if not os.path.isfile(p) or os.path.getsize(p) > MAX_BYTES or f.endswith((".jpg", ".png", ".mtl")):
                continue
            obj = read_text(p)
            mtl = None
            m = re.search(r"^\s*mtllib\s+(\S.*?)\s*$", obj, re.M)
            if m and os.path.isfile(os.path.join(d, m.group(1))):
                mtl_path = os.path.join(d, m.group(1))
                if os.path.getsize(mtl_path) <= MAX_BYTES:
                    mtl = read_text(mtl_path)
                    obj = obj[:m.start(1)] + "mesh.mtl" + obj[m.end(1):]
            write(out_dir, "assimp_" + os.path.basename(d) + "_" + f, json.dumps(MINIMAL), obj, mtl)
            count += 1
    extra = {
        "mtl": (dict(MINIMAL, objects=[{"mesh": "mesh.obj", "normals": "angle", "shading": "gouraud"}],
                     render={"transparency": {"method": "sorted"}}), SMALL_MTL_OBJ, SMALL_MTL),
        "primitives": (dict(MINIMAL, materials={"m": {"kd": [0.2, 0.4, 0.6], "ks": 1, "ns": 0, "alpha": 0.5}},
                            objects=[{"primitive": "sphere", "radius": 0.5, "segments": 5, "rings": 3, "material": "m"},
                                     {"primitive": "torus", "radius": 1, "tube": 0.1, "segments": 3, "rings": 3,
                                      "transform": {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]}},
                                     {"primitive": "cube", "size": [1, 2, 3], "normals": "average", "cull": "none"},
                                     {"primitive": "cylinder", "radius": 1, "height": 2, "segments": 3,
                                      "transform": {"translate": [1, 0, 0], "rotate": [0, 1, 0, 30], "scale": [1, -1, 2]}},
                                     {"primitive": "plane", "size": 3, "casts_shadows": False, "x_note": "x"}]), None, None),
        "lights": (dict(MINIMAL, objects=[{"primitive": "plane"}],
                        camera={"eye": [0, 1, 5], "target": [0, 0, 0], "up": [0, 1, 0], "projection": "orthographic",
                                "height": 4, "near": 0.01, "far": 1e4},
                        lights=[{"type": "ambient", "color": 0.1},
                                {"type": "point", "position": [1, 2, 3], "attenuation": [1, 0.1, 0.01],
                                 "shadow": {"method": "map", "resolution": 512, "bias": 0.01, "pcf": 3}},
                                {"type": "directional", "direction": [0, -1, 0], "shadow": {"method": "volume"}},
                                {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "cutoff": 30,
                                 "exponent": 8, "shadow": {"method": "planar", "plane": [0, 1, 0, 0]},
                                 "area": {"size": [1, 1], "samples": 4}}],
                        render={"reflection": "blinn-phong", "samples": 4, "perspective_correct": False,
                                "transparency": {"method": "linked-list", "max_layers": 8}}), None, None),
    }
    for name, (doc, obj, mtl) in extra.items():
        if obj is None and any("mesh" in o for o in doc.get("objects", [])):
            obj = SMALL_OBJ
        write(out_dir, "extra_" + name, json.dumps(doc, indent=1), obj, mtl)
        count += 1
    print("make_corpus: %d seeds in %s" % (count, out_dir))


if __name__ == "__main__":
    main()
