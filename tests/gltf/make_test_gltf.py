#!/usr/bin/env python3
"""Writes small glTF 2.0 files shaped like voxface's export, to test the glTF checks themselves.

    make_test_gltf.py OUT.glb|OUT.gltf [--variant V]

The file follows the exporter's conventions (tests/gltf/README.md): one node `voxface_head` whose
mesh has two primitives (a textured, unlit face grid and a dark mouth-cavity grid) sharing five
morph targets (POSITION only), mesh.extras.targetNames, mesh.weights all 0, and one animation
`speech` of the weights, LINEAR, 25 fps. Units are pixels of a 360x288 frame, y up, facing +z.
A .gltf embeds its buffer as a base64 data: URI and, to exercise the checks' readers, interleaves
the vertex attributes (byteStride) and stores the weights as a sparse accessor.

Variants, each a defect one check must catch:
  good        passes every check
  bad-count   TEXCOORD_0 has one element fewer than POSITION (the validator must fail)
  dup-names   two targets named alike; Blender renames the second (the Blender check must fail)
  over-range  one weight 1.5 after the first keyframe; Blender 3.4 clamps it (Blender check)
  static      every keyframe has the same weights: nothing moves (the three.js check must fail)
"""
import argparse
import base64
import json
import math
import struct
import zlib

FPS = 25
FRAMES = 50
NAMES = ["jawOpen", "mouthClose", "mode01+", "mode01-", "rest"]
FLOAT, USHORT = 5126, 5123


def png(width, height, pixel):
    """An RGB PNG; pixel(x, y) -> (r, g, b). Stripes give moving geometry visible texture."""
    raw = b"".join(b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def grid(x0, x1, y0, y1, nx, ny, z):
    """Vertices, normals, uvs and triangle indices of an nx by ny grid, z = z(x, y) facing +z."""
    pos, nrm, uv, idx = [], [], [], []
    for j in range(ny):
        for i in range(nx):
            u, v = i / (nx - 1), j / (ny - 1)
            x, y = x0 + u * (x1 - x0), y1 - v * (y1 - y0)
            pos.append((x, y, z(x, y)))
            h = 0.5  # normal from the central difference of z
            n = (z(x - h, y) - z(x + h, y), z(x, y - h) - z(x, y + h), 2 * h)
            length = math.sqrt(sum(c * c for c in n))
            nrm.append(tuple(c / length for c in n))
            uv.append((u, v))
    for j in range(ny - 1):
        for i in range(nx - 1):
            a = j * nx + i
            idx += [a, a + nx, a + 1, a + 1, a + nx, a + nx + 1]  # counter-clockwise seen from +z
    return pos, nrm, uv, idx


def displacements(pos, mouth):
    """The five targets' POSITION displacements for the vertices pos; mouth = (x, y) centre."""
    mx, my = mouth
    out = {name: [] for name in NAMES}
    for x, y, _ in pos:
        near = math.exp(-((x - mx) ** 2 + (y - my) ** 2) / (2 * 30.0 ** 2))
        below = 1.0 if y < my else 0.3
        side = (x - mx) / 40.0
        out["jawOpen"].append((0.0, -28.0 * near * below, 0.0))
        out["mouthClose"].append((0.0, 10.0 * near * below, 2.0 * near))
        out["mode01+"].append((12.0 * side * near, 0.0, 0.0))
        out["mode01-"].append((-12.0 * side * near, 0.0, 0.0))
        out["rest"].append((0.0, 0.0, -1.0 * near))
    return [out[name] for name in NAMES]


def weights(variant):
    rows = []
    for f in range(FRAMES):
        s = 0.5 - 0.5 * math.cos(2 * math.pi * f / 20)  # 0 at frame 0, 1 at frame 10, 30
        rows.append([s, 0.4 * (1 - s), 0.6 * s * (f / FRAMES), 0.3 * (1 - f / FRAMES), 0.2])
    if variant == "static":
        rows = [rows[7]] * FRAMES
    if variant == "over-range":
        rows[30][0] = 1.5
    return rows


class Builder:
    def __init__(self):
        self.bin = bytearray()
        self.gltf = {"bufferViews": [], "accessors": []}

    def view(self, data, target=None, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        bv = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            bv["target"] = target
        if stride:
            bv["byteStride"] = stride
        self.bin += data
        self.gltf["bufferViews"].append(bv)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, view, offset, ctype, count, kind, values=None):
        acc = {"bufferView": view, "componentType": ctype, "count": count, "type": kind}
        if offset:
            acc["byteOffset"] = offset
        if values is not None:  # min and max: required for POSITION and animation input
            width = len(values[0])
            acc["min"] = [min(v[c] for v in values) for c in range(width)]
            acc["max"] = [max(v[c] for v in values) for c in range(width)]
        self.gltf["accessors"].append(acc)
        return len(self.gltf["accessors"]) - 1

    def floats(self, rows, kind, bounds=False, target=None):
        data = b"".join(struct.pack("<%df" % len(r), *r) for r in rows)
        # round the bounds to float32, as the validator compares them with the stored values
        rows32 = [struct.unpack("<%df" % len(r), struct.pack("<%df" % len(r), *r)) for r in rows]
        return self.accessor(self.view(data, target), 0, FLOAT, len(rows), kind, rows32 if bounds else None)

    def interleaved(self, pos, nrm, uv):
        """POSITION, NORMAL, TEXCOORD_0 in one buffer view with byteStride 32."""
        data = b"".join(struct.pack("<8f", *p, *n, *t) for p, n, t in zip(pos, nrm, uv))
        v = self.view(data, 34962, stride=32)
        pos32 = [struct.unpack("<3f", struct.pack("<3f", *p)) for p in pos]
        return (self.accessor(v, 0, FLOAT, len(pos), "VEC3", pos32),
                self.accessor(v, 12, FLOAT, len(pos), "VEC3"),
                self.accessor(v, 24, FLOAT, len(pos), "VEC2"))

    def sparse_floats(self, flat):
        """A SCALAR float accessor of flat with only the non-zero values stored (sparse)."""
        nz = [(i, v) for i, v in enumerate(flat) if v != 0.0]
        acc = {"componentType": FLOAT, "count": len(flat), "type": "SCALAR",
               "sparse": {"count": len(nz),
                          "indices": {"bufferView": self.view(b"".join(struct.pack("<I", i) for i, _ in nz)),
                                      "componentType": 5125},
                          "values": {"bufferView": self.view(b"".join(struct.pack("<f", v) for _, v in nz))}}}
        self.gltf["accessors"].append(acc)
        return len(self.gltf["accessors"]) - 1


def build(variant, interleave):
    b = Builder()
    mouth = (180.0, 110.0)
    face = grid(110, 250, 50, 240, 15, 19, lambda x, y: 30.0 * max(0.0, 1 - ((x - 180) / 90) ** 2 - ((y - 145) / 110) ** 2))
    cavity = grid(155, 205, 95, 125, 6, 4, lambda x, y: -4.0)
    prims = []
    for material, (pos, nrm, uv, idx) in enumerate((face, cavity)):
        if variant == "bad-count" and material == 0:
            uv = uv[:-1]
        if interleave and material == 0 and len(uv) == len(pos):
            p, n, t = b.interleaved(pos, nrm, uv)
        else:
            p, n = b.floats(pos, "VEC3", True, 34962), b.floats(nrm, "VEC3", target=34962)
            t = b.floats(uv, "VEC2", target=34962) if material == 0 else None  # the cavity is untextured
        attributes = {"POSITION": p, "NORMAL": n}
        if t is not None:
            attributes["TEXCOORD_0"] = t
        i = b.accessor(b.view(struct.pack("<%dH" % len(idx), *idx), 34963), 0, USHORT, len(idx), "SCALAR")
        targets = [{"POSITION": b.floats(d, "VEC3", True, 34962)} for d in displacements(pos, mouth)]
        prims.append({"attributes": attributes, "indices": i, "material": material, "mode": 4, "targets": targets})

    stripes = png(64, 64, lambda x, y: (230, 180, 150) if (x // 4 + y // 4) % 2 else (120, 60, 40))
    image_view = b.view(stripes)
    rows = weights(variant)
    times = b.floats([(f / FPS,) for f in range(FRAMES)], "SCALAR", bounds=True)
    flat = [w for row in rows for w in row]
    out = b.sparse_floats(flat) if interleave else b.floats([(w,) for w in flat], "SCALAR")
    names = list(NAMES)
    if variant == "dup-names":
        names[3] = names[2]
    unlit = {"KHR_materials_unlit": {}}
    g = b.gltf
    g.update({
        "asset": {"version": "2.0", "generator": "voxface tests/gltf/make_test_gltf.py"},
        "extensionsUsed": ["KHR_materials_unlit"],
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "voxface_head", "mesh": 0}],
        "meshes": [{"name": "voxface_head", "primitives": prims, "weights": [0.0] * len(NAMES),
                    "extras": {"targetNames": names}}],
        "materials": [
            {"name": "face", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0},
             "extensions": unlit},
            {"name": "mouth_cavity", "pbrMetallicRoughness": {"baseColorFactor": [0.12, 0.03, 0.03, 1.0],
                                                              "metallicFactor": 0.0}, "extensions": unlit}],
        "textures": [{"sampler": 0, "source": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071}],
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "animations": [{"name": "speech", "samplers": [{"input": times, "output": out, "interpolation": "LINEAR"}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}],
    })
    while len(b.bin) % 4:
        b.bin.append(0)
    g["buffers"] = [{"byteLength": len(b.bin)}]
    return g, bytes(b.bin)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--variant", default="good", choices=["good", "bad-count", "dup-names", "over-range", "static"])
    a = ap.parse_args()
    text = a.out.endswith(".gltf")
    g, blob = build(a.variant, interleave=text)
    if text:
        g["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
        with open(a.out, "w") as f:
            json.dump(g, f, indent=1)
        return
    js = json.dumps(g, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)  # chunks are 4-byte aligned: JSON padded with spaces, BIN with zeros
    with open(a.out, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, 12 + 8 + len(js) + 8 + len(blob)))
        f.write(struct.pack("<II", len(js), 0x4E4F534A) + js)
        f.write(struct.pack("<II", len(blob), 0x004E4942) + blob)


if __name__ == "__main__":
    main()
