#!/usr/bin/env python3
"""Writes a textured glTF 2.0 model from an OBJ with texture coordinates.

usage: make_gltf.py MODEL.obj TEXTURE.png OUT.gltf

OUT.gltf (JSON), OUT.bin beside it (positions, normals, texture coordinates
and indices, little-endian float32 / uint32) and one material whose
baseColorTexture is TEXTURE.png, named by its file name (so the texture must
lie beside OUT.gltf; clraster reads external images, not embedded ones).
Standard library only. The OBJ's faces may be polygons (split as fans);
corners with the same (v, vt) pair share a vertex. Normals are the
area-weighted face normals summed per OBJ position (spot.obj has none), so
they stay smooth across the texture seams where a position is split into
several glTF vertices. glTF's texture origin is the top-left corner, OBJ's
the bottom-left: v is flipped.
"""
import argparse
import json
import os
import struct


def read_obj(path):
    positions, uvs, corners = [], [], {}
    vertices, indices = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                positions.append(tuple(float(x) for x in parts[1:4]))
            elif parts[0] == "vt":
                uvs.append((float(parts[1]), float(parts[2]) if len(parts) > 2 else 0.0))
            elif parts[0] == "f":
                ids = []
                for c in parts[1:]:
                    fields = c.split("/")
                    v = int(fields[0])
                    t = int(fields[1]) if len(fields) > 1 and fields[1] else 0
                    v = v - 1 if v > 0 else len(positions) + v
                    t = t - 1 if t > 0 else (len(uvs) + t if t < 0 else -1)
                    if t < 0:
                        raise SystemExit(f"make_gltf: {path}: a face corner has no texture coordinates")
                    if (v, t) not in corners:
                        corners[(v, t)] = len(vertices)
                        vertices.append((v, t))
                    ids.append(corners[(v, t)])
                for k in range(1, len(ids) - 1):
                    indices += [ids[0], ids[k], ids[k + 1]]
    return positions, vertices, [uvs[t] for _, t in vertices], indices


def smooth_normals(positions, vertices, indices):
    """Per glTF vertex, the normalised sum of the face normals (area-weighted) at its OBJ position."""
    acc = [[0.0, 0.0, 0.0] for _ in positions]
    for i in range(0, len(indices), 3):
        a, b, c = (positions[vertices[indices[i + k]][0]] for k in range(3))
        e1 = [b[k] - a[k] for k in range(3)]
        e2 = [c[k] - a[k] for k in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        for k in range(3):
            for j in range(3):
                acc[vertices[indices[i + k]][0]][j] += n[j]
    out = []
    for v, _ in vertices:
        n = acc[v]
        length = sum(x * x for x in n) ** 0.5
        out.append(tuple(x / length for x in n) if length > 0 else (0.0, 1.0, 0.0))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("obj")
    ap.add_argument("texture")
    ap.add_argument("out")
    a = ap.parse_args()
    positions, vertices, uv, idx = read_obj(a.obj)
    if not idx:
        raise SystemExit(f"make_gltf: {a.obj}: no faces")
    pos = [positions[v] for v, _ in vertices]
    blob = b"".join(struct.pack("<3f", *p) for p in pos)
    normal_offset = len(blob)
    blob += b"".join(struct.pack("<3f", *n) for n in smooth_normals(positions, vertices, idx))
    uv_offset = len(blob)
    blob += b"".join(struct.pack("<2f", u, 1.0 - v) for u, v in uv)
    idx_offset = len(blob)
    blob += struct.pack(f"<{len(idx)}I", *idx)
    bin_name = os.path.splitext(os.path.basename(a.out))[0] + ".bin"
    lo = [min(p[k] for p in pos) for k in range(3)]
    hi = [max(p[k] for p in pos) for k in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "clraster examples/textured-spot/make_gltf.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": os.path.splitext(os.path.basename(a.obj))[0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
        "materials": [{"name": "textured", "pbrMetallicRoughness": {
            "baseColorTexture": {"index": 0}, "metallicFactor": 0.0, "roughnessFactor": 0.45}}],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"wrapS": 10497, "wrapT": 10497}],  # REPEAT
        "images": [{"uri": os.path.basename(a.texture)}],
        "buffers": [{"uri": bin_name, "byteLength": len(blob)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": normal_offset, "target": 34962},
            {"buffer": 0, "byteOffset": normal_offset, "byteLength": uv_offset - normal_offset, "target": 34962},
            {"buffer": 0, "byteOffset": uv_offset, "byteLength": idx_offset - uv_offset, "target": 34962},
            {"buffer": 0, "byteOffset": idx_offset, "byteLength": len(blob) - idx_offset, "target": 34963}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(pos), "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": len(pos), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": len(uv), "type": "VEC2"},
            {"bufferView": 3, "componentType": 5125, "count": len(idx), "type": "SCALAR"}],
    }
    with open(os.path.join(os.path.dirname(os.path.abspath(a.out)), bin_name), "wb") as f:
        f.write(blob)
    with open(a.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"make_gltf: {a.out}: {len(pos)} vertices, {len(idx) // 3} triangles, texture {os.path.basename(a.texture)}")


if __name__ == "__main__":
    main()
