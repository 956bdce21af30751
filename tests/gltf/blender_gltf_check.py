"""Blender's glTF importer reads voxface's morph targets and their animation as the file means them.

    blender -b --factory-startup --python-exit-code 1 --python blender_gltf_check.py -- FILE

Reads the file itself (GLB chunks, or .gltf JSON with data: URIs), imports it with
bpy.ops.import_scene.gltf, and checks that the mesh's shape keys after "Basis" are named
mesh.extras.targetNames in order; that Basis spans the file's POSITION box (y up turned to z up)
and each shape key moves a vertex as far as its target does at most; and that at every keyframe
of animation 0 (and half-way between two) each shape key's value, as Blender evaluates it, is the
file's weight within 1e-4. Exit 0 when all match, 1 on the
first kind of mismatch (one line 'FAIL: FILE: ...'), after printing what was compared.

What Blender 3.4's importer (io_scene_gltf2 3.4.50) does, and so what this check does about it:
  * fps: a keyframe at t seconds lands on frame t * scene.render.fps (fps_base is ignored), with
    t = 0 on frame 0. The scene's fps is set to the file's frame rate, derived from the keyframe
    times, before the import, so keyframes fall on whole frames; times are still compared at
    t * render.fps with a subframe, so a rate that is not a whole number is checked too.
  * actions: each animation becomes an action on the mesh's shape-key datablock (Key), stashed on a
    muted NLA track named after the animation; the first animation's action is then made the
    active one. The check requires that action to be active and evaluates it with frame_set.
  * slider ranges: a shape key's value is clamped to [slider_min, slider_max] (default [0, 1]),
    on evaluation too. The importer widens the range for the mesh's default weights and, meaning
    to do so for the animation, looks only at the first keyframe's value (min(coords[1:2])), so
    a weight outside [0, 1] later in the animation is clamped. The check reads key_blocks' values
    (what Blender shows and deforms with), never widens a range, and so fails on such a weight,
    saying the action's own f-curve holds the file's value and Blender clamps it.
"""
import base64
import json
import math
import os
import struct
import sys

import bpy

TOLERANCE = 1e-4
COMPONENTS = {5120: "b", 5121: "B", 5122: "h", 5123: "H", 5125: "I", 5126: "f"}
NORMALISE = {5120: 127.0, 5121: 255.0, 5122: 32767.0, 5123: 65535.0}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}

path = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv and len(sys.argv) > sys.argv.index("--") + 1 else None


def fail(problem):
    print("FAIL: %s: %s" % (path, problem))
    sys.exit(1)


def load(file):
    """The glTF JSON and its buffers' bytes, from a .glb or a .gltf (data: URIs or files beside it)."""
    with open(file, "rb") as f:
        data = f.read()
    chunks = []
    if data[:4] == b"glTF":
        _, _, length = struct.unpack_from("<III", data, 0)
        at = 12
        while at + 8 <= min(length, len(data)):
            size, kind = struct.unpack_from("<II", data, at)
            chunks.append((kind, data[at + 8:at + 8 + size]))
            at += 8 + size + (-size % 4)
        gltf = json.loads(next(c for k, c in chunks if k == 0x4E4F534A).decode("utf-8"))
    else:
        gltf = json.loads(data.decode("utf-8"))
    binary = [c for k, c in chunks if k == 0x004E4942]
    buffers = []
    for i, buffer in enumerate(gltf.get("buffers", [])):
        uri = buffer.get("uri")
        if uri is None:  # the GLB's BIN chunk (only buffer 0 may have no uri)
            buffers.append(binary[0] if i == 0 and binary else fail("buffer %d has no uri and no BIN chunk" % i))
        elif uri.startswith("data:"):
            head, _, body = uri.partition(",")
            buffers.append(base64.b64decode(body) if head.endswith(";base64") else body.encode())
        else:
            with open(os.path.join(os.path.dirname(file), uri), "rb") as f:
                buffers.append(f.read())
    return gltf, buffers


def read_accessor(gltf, buffers, index):
    """Accessor index as a list of tuples of floats: byteOffset, byteStride, componentType,
    normalized and sparse honoured."""
    acc = gltf["accessors"][index]
    ctype, width, count = acc["componentType"], WIDTH[acc["type"]], acc["count"]
    fmt = "<" + COMPONENTS[ctype] * width
    rows = [(0.0,) * width] * count
    if "bufferView" in acc:
        view = gltf["bufferViews"][acc["bufferView"]]
        blob = buffers[view["buffer"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        stride = view.get("byteStride") or struct.calcsize(fmt)
        rows = [struct.unpack_from(fmt, blob, start + i * stride) for i in range(count)]
    sparse = acc.get("sparse")
    if sparse:
        def view_rows(part, fmt_):
            view = gltf["bufferViews"][part["bufferView"]]
            start = view.get("byteOffset", 0) + part.get("byteOffset", 0)
            size = struct.calcsize(fmt_)
            return [struct.unpack_from(fmt_, buffers[view["buffer"]], start + i * size) for i in range(sparse["count"])]
        where = [r[0] for r in view_rows(sparse["indices"], "<" + COMPONENTS[sparse["indices"]["componentType"]])]
        rows = list(rows)
        for i, r in zip(where, view_rows(sparse["values"], fmt)):
            rows[i] = r
    if acc.get("normalized") and ctype in NORMALISE:
        rows = [tuple(max(c / NORMALISE[ctype], -1.0) for c in r) for r in rows]
    return [tuple(float(c) for c in r) for r in rows]


def expected_animation(gltf, buffers):
    """(mesh index, keyframe times, weights per keyframe) of animation 0's weights channel."""
    anims = gltf.get("animations") or fail("no animations")
    channels = [c for c in anims[0]["channels"] if c["target"].get("path") == "weights"]
    if len(channels) != 1:
        fail("animation 0 has %d weights channels, expected 1" % len(channels))
    node = gltf["nodes"][channels[0]["target"]["node"]]
    sampler = anims[0]["samplers"][channels[0]["sampler"]]
    if sampler.get("interpolation", "LINEAR") != "LINEAR":
        fail("interpolation %s, expected LINEAR" % sampler["interpolation"])
    times = [r[0] for r in read_accessor(gltf, buffers, sampler["input"])]
    flat = [r[0] for r in read_accessor(gltf, buffers, sampler["output"])]
    targets = len(gltf["meshes"][node["mesh"]]["primitives"][0].get("targets", []))
    if not targets or len(flat) != len(times) * targets:
        fail("%d weights for %d keyframes of %d targets" % (len(flat), len(times), targets))
    return node["mesh"], times, [flat[i * targets:(i + 1) * targets] for i in range(len(times))]


def frame_rate(times):
    """The file's frame rate: 1 / the median step between keyframes."""
    steps = sorted(b - a for a, b in zip(times, times[1:]))
    if not steps or steps[0] <= 0:
        fail("keyframe times are not increasing")
    return 1.0 / steps[len(steps) // 2]


def shim_numpy_bool():
    """Debian 12's Blender 3.4.1 runs on the system's numpy 1.24, which removed np.bool; the
    importer's default shading guess (import_shading='NORMALS') uses it and every import of a mesh
    with normals dies with AttributeError. Blender's own 3.4 builds bundle numpy 1.23, where
    np.bool is the builtin bool, so restoring that alias imports exactly as users' Blender does."""
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
        print("note: numpy %s has no np.bool (Debian's Blender 3.4 importer needs it): aliased to bool" % numpy.__version__)


def expected_geometry(gltf, buffers, mesh_index):
    """The mesh's bounding box over every primitive's POSITION (from the data, not min/max) and,
    per target, the largest displacement over all primitives: what Blender's shape keys must show
    whatever order or merging of vertices its importer chooses."""
    low, high, largest = [math.inf] * 3, [-math.inf] * 3, None
    for prim in gltf["meshes"][mesh_index]["primitives"]:
        for p in read_accessor(gltf, buffers, prim["attributes"]["POSITION"]):
            low = [min(a, b) for a, b in zip(low, p)]
            high = [max(a, b) for a, b in zip(high, p)]
        sizes = [max((math.hypot(*d) for d in read_accessor(gltf, buffers, t["POSITION"])), default=0.0)
                 for t in prim.get("targets", [])]
        largest = sizes if largest is None else [max(a, b) for a, b in zip(largest, sizes)]
    return low, high, largest or []


def blender_geometry(key):
    """Blender's Basis bounding box and each shape key's largest displacement from Basis."""
    basis = [tuple(d.co) for d in key.key_blocks[0].data]
    low = [min(p[c] for p in basis) for c in range(3)]
    high = [max(p[c] for p in basis) for c in range(3)]
    largest = [max((math.dist(d.co, b) for d, b in zip(kb.data, basis)), default=0.0) for kb in list(key.key_blocks)[1:]]
    return low, high, largest


def fmt(values):
    return "(" + ", ".join("%.4g" % v for v in values) + ")"


def distance(a, b):
    return sum(abs(x - y) for x, y in zip(a, b))


def main():
    if path is None:
        print("usage: blender -b --factory-startup --python-exit-code 1 --python blender_gltf_check.py -- FILE")
        sys.exit(2)
    try:
        gltf, buffers = load(path)
        mesh_index, times, weights = expected_animation(gltf, buffers)
    except (OSError, ValueError, KeyError, IndexError, StopIteration, struct.error) as e:
        fail("cannot read the file itself: %s: %s" % (type(e).__name__, e))
    names = list(gltf["meshes"][mesh_index].get("extras", {}).get("targetNames", []))
    if len(names) != len(weights[0]):
        fail("mesh %d has %d targets but %d extras.targetNames" % (mesh_index, len(weights[0]), len(names)))
    fps = frame_rate(times)

    bpy.ops.wm.read_factory_settings(use_empty=True)  # no default cube among the mesh objects
    scene = bpy.context.scene
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps  # the scene's real rate is the file's
    print("file: %s, %d targets, %d keyframes %.3f-%.3f s, %.3f fps (scene fps %d, fps_base %.6f)"
          % (path, len(names), len(times), times[0], times[-1], fps, scene.render.fps, scene.render.fps_base))
    shim_numpy_bool()
    result = bpy.ops.import_scene.gltf(filepath=os.path.abspath(path))
    if "FINISHED" not in result:
        fail("bpy.ops.import_scene.gltf returned %s" % result)

    meshes = [o for o in scene.objects if o.type == "MESH"]
    if len(meshes) != 1:
        fail("%d mesh objects after import (%s), expected 1" % (len(meshes), [o.name for o in meshes]))
    obj = meshes[0]
    key = obj.data.shape_keys
    blocks = list(key.key_blocks) if key else []
    got = [b.name for b in blocks]
    print("object %s: %d vertices, %d materials, shape keys %s" % (obj.name, len(obj.data.vertices), len(obj.data.materials), got))
    if got[:1] != ["Basis"] or got[1:] != names:
        fail("shape keys %s, expected Basis then extras.targetNames %s" % (got, names))
    # Geometry: glTF's +y up is Blender's +z, so a file point (x, y, z) is Blender's (x, -z, y).
    want_low, want_high, want_sizes = expected_geometry(gltf, buffers, mesh_index)
    low, high, sizes = blender_geometry(key)
    mapped_low = [want_low[0], -want_high[2], want_low[1]]
    mapped_high = [want_high[0], -want_low[2], want_high[1]]
    scale = max(h - l for l, h in zip(want_low, want_high)) or 1.0
    print("Basis box %s-%s, file's in Blender axes %s-%s; largest displacement per key %s, in the file %s"
          % (fmt(low), fmt(high), fmt(mapped_low), fmt(mapped_high), fmt(sizes), fmt(want_sizes)))
    if max(abs(a - b) for a, b in zip(low + high, mapped_low + mapped_high)) > 1e-4 * scale:
        fail("Blender's Basis spans %s-%s, the file's POSITION %s-%s in Blender's axes"
             % (fmt(low), fmt(high), fmt(mapped_low), fmt(mapped_high)))
    for name, got_size, want_size in zip(names, sizes, want_sizes):
        if abs(got_size - want_size) > 1e-4 * scale:
            fail("shape key %s moves a vertex at most %.6g in Blender, target %s at most %.6g in the file"
                 % (name, got_size, name, want_size))

    action = key.animation_data.action if key.animation_data else None
    if action is None:
        fail("no action is active on the shape keys after import")
    curves = {c.data_path: c for c in action.fcurves}
    print("active action %s on %s, %d f-curves; NLA tracks %s"
          % (action.name, key.name, len(curves), [t.name for t in key.animation_data.nla_tracks]))

    # Every keyframe; the two printed in full: the one whose weights differ most from the first
    # keyframe's, and the one (not the first) that differs most from that.
    a = max(range(len(times)), key=lambda i: distance(weights[i], weights[0]))
    b = max((i for i in range(1, len(times)) if i != a), key=lambda i: distance(weights[i], weights[a]), default=a)
    # And half-way between keyframe a and its neighbour: LINEAR must stay linear in Blender.
    n = a - 1 if a > 0 else min(1, len(times) - 1)
    probes = [(str(i), t, w) for i, (t, w) in enumerate(zip(times, weights))]
    probes.append(("%d-%d half-way" % (a, n), (times[a] + times[n]) / 2,
                   [(x + y) / 2 for x, y in zip(weights[a], weights[n])]))
    worst = (-1.0, None)
    for label, t, want in probes:
        at = t * scene.render.fps  # where the importer put time t
        scene.frame_set(math.floor(at), subframe=at - math.floor(at))
        for name, w in zip(names, want):
            value = key.key_blocks[name].value
            finite = math.isfinite(value) and math.isfinite(w)
            error = abs(value - w) if finite else math.inf  # a NaN must not compare as a match
            if label in (str(a), str(b)) or "half" in label:
                print("  keyframe %-12s t=%.3f s frame %7.3f %-16s file %.6f blender %.6f" % (label, t, at, name, w, value))
            if error > worst[0]:
                worst = (error, (label, t, at, name, w, value))
    print("compared %d shape keys at %d keyframes and 1 time half-way; printed: keyframe %d (most different from the "
          "first), %d (most different from %d, not the first); largest |blender - file| %.2e"
          % (len(names), len(times), a, b, a, worst[0]))
    if worst[0] > TOLERANCE:
        i, t, at, name, want, value = worst[1]
        kb = key.key_blocks[name]
        curve = curves.get('key_blocks["%s"].value' % bpy.utils.escape_identifier(name))
        raw = curve.evaluate(at) if curve else float("nan")
        why = ""
        if curve and abs(raw - want) <= TOLERANCE:
            why = ("; the action's f-curve holds %.6f but Blender clamps the value to its slider range [%g, %g]"
                   " (the 3.4 importer widens it only for the first keyframe)" % (raw, kb.slider_min, kb.slider_max))
        fail("shape key %s at keyframe %s (t=%.3f s, frame %.3f) is %.6f in Blender, %.6f in the file%s"
             % (name, i, t, at, value, want, why))
    print("PASS: %s: %d shape keys named as extras.targetNames, shaped and animated as in the file" % (path, len(names)))


main()
