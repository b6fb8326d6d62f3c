#!/usr/bin/env python3
"""Writes the low-poly render meshes of the two characters as binary glTF 2.0 (.glb).

  python3 assets/meshes/make_meshes.py      # rewrites assets/meshes/human/*.glb

One mesh per segment, in the segment's body frame (origin at the joint that moves it, y up, the
character facing +x), sized from assets/models/make_characters.py: boxes for the trunk and feet,
eight-sided prisms with pointed caps ("capsule-ish") for the limbs, a faceted ball for the head.
Left and right bodies share a mesh (each is symmetric about z = 0). Flat shading: every face has
its own vertices and normal. Python 3 standard library only.
"""
import json
import math
import os
import struct
import sys

sys.dont_write_bytecode = True  # no __pycache__ in assets/

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "models"))
import make_characters as mc  # noqa: E402  (segment sizes)

# ------------------------------------------------------------------------------------------------
# Geometry: lists of triangles, each three (x, y, z) points, counter-clockwise seen from outside.


def box(size, centre):
    sx, sy, sz = (s / 2 for s in size)
    cx, cy, cz = centre
    c = [(cx + x * sx, cy + y * sy, cz + z * sz) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    # Corner index = 4*(x>0) + 2*(y>0) + (z>0); each face as a quad, outward winding.
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, d, e in quads:
        tris += [(c[a], c[b], c[d]), (c[a], c[d], c[e])]
    return fix_winding(tris, centre)


def prism(top, bottom, radius, sides=8, cap=None, scale_x=1.0):
    """A prism along y from y=top down to y=bottom, with pointed caps of height `cap`."""
    cap = radius * 0.6 if cap is None else cap
    ring = [(scale_x * radius * math.cos(2 * math.pi * k / sides), radius * math.sin(2 * math.pi * k / sides))
            for k in range(sides)]
    y0, y1 = top - cap, bottom + cap
    tip_top, tip_bottom = (0.0, top, 0.0), (0.0, bottom, 0.0)
    tris = []
    for k in range(sides):
        (ax, az), (bx, bz) = ring[k], ring[(k + 1) % sides]
        a0, b0, a1, b1 = (ax, y0, az), (bx, y0, bz), (ax, y1, az), (bx, y1, bz)
        tris += [(a0, b1, b0), (a0, a1, b1)]        # side
        tris.append((tip_top, a0, b0))               # top cap
        tris.append((tip_bottom, b1, a1))            # bottom cap
    return fix_winding(tris, (0.0, (top + bottom) / 2, 0.0))


def ball(centre, radius, rings=4, sides=8):
    cx, cy, cz = centre
    pts = lambda i, k: (cx + radius * math.sin(math.pi * i / rings) * math.cos(2 * math.pi * k / sides),
                        cy + radius * math.cos(math.pi * i / rings),
                        cz + radius * math.sin(math.pi * i / rings) * math.sin(2 * math.pi * k / sides))
    tris = []
    for i in range(rings):
        for k in range(sides):
            a, b, c, d = pts(i, k), pts(i, k + 1), pts(i + 1, k), pts(i + 1, k + 1)
            if i > 0:
                tris.append((a, b, c))
            if i < rings - 1:
                tris.append((b, d, c))
    return fix_winding(tris, centre)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def fix_winding(tris, inside):
    """Orients every triangle of a convex piece so that its normal points away from `inside`."""
    out = []
    for t in tris:
        n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
        centroid = tuple(sum(p[i] for p in t) / 3 for i in range(3))
        out.append(t if dot(n, sub(centroid, inside)) >= 0 else (t[0], t[2], t[1]))
    return out


# ------------------------------------------------------------------------------------------------
# The segments, sized from the model (see make_characters.py for the numbers and their sources).

L = mc.L
SKIN, SHIRT, TROUSERS, SHOES = (0.85, 0.68, 0.55, 1), (0.25, 0.42, 0.70, 1), (0.20, 0.22, 0.28, 1), (0.12, 0.10, 0.10, 1)


def segments():
    tc = mc.TRUNK_COLLISION
    fb = mc.FOOT_BOX
    hb = mc.HAND_BOX
    hand_box = lambda top: box(hb["size"], (0.0, top - L["hand"] / 2, 0.0))
    head = mc.HEAD_SPHERE
    forearm = prism(0.0, -L["forearm"], mc.RADIUS["forearm"])
    return {
        "pelvis": (TROUSERS, box(tc["pelvis"]["size"], tc["pelvis"]["position"])),
        "abdomen": (SHIRT, box(tc["abdomen"]["size"], tc["abdomen"]["position"])),
        "thorax": (SHIRT, box(tc["thorax"]["size"], tc["thorax"]["position"])),
        "head": (SKIN, ball(head["position"], head["radius"]) + prism(0.11, 0.0, 0.045, sides=6)),
        "upper_arm": (SHIRT, prism(0.0, -L["upper_arm"], mc.RADIUS["upper_arm"])),
        "forearm": (SKIN, forearm),
        "hand": (SKIN, hand_box(0.0)),
        "forearm_hand": (SKIN, forearm + hand_box(-L["forearm"])),
        "thigh": (TROUSERS, prism(0.0, -L["thigh"], mc.RADIUS["thigh"])),
        "shank": (TROUSERS, prism(0.0, -L["shank"], mc.RADIUS["shank"])),
        "foot": (SHOES, box(fb["size"], fb["position"])),
    }


# ------------------------------------------------------------------------------------------------
# glTF 2.0 binary: one mesh, one primitive (POSITION, NORMAL, uint16 indices), one material.


def glb(name, color, tris):
    positions, normals = [], []
    for t in tris:
        n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
        length = math.sqrt(dot(n, n)) or 1.0
        n = tuple(x / length for x in n)
        for p in t:
            positions.append(p)
            normals.append(n)
    count = len(positions)
    indices = list(range(count))
    pos_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    nor_bytes = b"".join(struct.pack("<3f", *n) for n in normals)
    idx_bytes = struct.pack(f"<{count}H", *indices)
    idx_bytes += b"\0" * (-len(idx_bytes) % 4)
    binary = pos_bytes + nor_bytes + idx_bytes
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    doc = {
        "asset": {"version": "2.0", "generator": "stuntman assets/meshes/make_meshes.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0, "name": name}],
        "meshes": [{"name": name, "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"name": name, "pbrMetallicRoughness": {"baseColorFactor": list(color), "metallicFactor": 0.0,
                                                               "roughnessFactor": 0.8}}],
        "buffers": [{"byteLength": len(binary)}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos_bytes), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos_bytes), "byteLength": len(nor_bytes), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos_bytes) + len(nor_bytes), "byteLength": count * 2, "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": count, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": count, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": count, "type": "SCALAR"},
        ],
    }
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    total = 12 + 8 + len(js) + 8 + len(binary)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js +
            struct.pack("<I4s", len(binary), b"BIN\0") + binary)


def main():
    out_dir = os.path.join(HERE, "human")
    os.makedirs(out_dir, exist_ok=True)
    for name, (color, tris) in segments().items():
        data = glb(name, color, tris)
        with open(os.path.join(out_dir, f"{name}.glb"), "wb") as f:
            f.write(data)
        print(f"human/{name}.glb: {len(tris)} triangles, {len(data)} bytes")


if __name__ == "__main__":
    main()
