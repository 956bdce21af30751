"""The voxface add-on in a background Blender (run.sh; docs/blender.md).

    blender -b --factory-startup --python-use-system-env --python-exit-code 1 \\
        --python addon_test.py -- ADDON_DIR SPEECH OUT

Installs the add-on from a zip of ADDON_DIR, then animates SPEECH onto (a) a mesh with the 52
ARKit shape keys made here, through the Python bindings and again through the CLI; (b) no target,
which imports voxface's head; (c) a 2D rig whose mouth shapes are one action each, the sound taken from the sequencer's strip. The keyed values
at 3 frames must equal OUT/speech.controls.csv's (the CLI's ARKit weights) and OUT/speech.tsv's cues
within 1e-6; the mapping (one shape key renamed and remapped) must survive a save and reload; a
render of the most open frame must differ from the most closed one in the mouth region (both
saved as OUT/open.png, OUT/closed.png); a missing model, a silent sound and a target without
matching shape keys must each be an error report naming the problem, with no action made.
Prints what it compared; exits 1 on the first failure ('FAIL: ...')."""
import csv
import math
import os
import shutil
import struct
import sys
import wave

import addon_utils
import bpy

ADDON_DIR, SPEECH, OUT = sys.argv[sys.argv.index("--") + 1:][:3]
TOLERANCE = 1e-6
FRAMES = (20, 101, 222)  # scene frames checked (the speech is 11 s: 275 frames at 25 fps)


def fail(problem):
    print("FAIL: " + problem)
    sys.exit(1)


def check(condition, problem):
    if not condition:
        fail(problem)


def install():
    archive = shutil.make_archive(os.path.join(OUT, "voxface_blender"), "zip", os.path.dirname(ADDON_DIR),
                                  os.path.basename(ADDON_DIR))
    bpy.ops.preferences.addon_install(filepath=archive, overwrite=True)
    bpy.ops.preferences.addon_enable(module="voxface_blender")
    check(addon_utils.check("voxface_blender")[1], "the add-on did not enable")
    print("installed and enabled", archive)


def arkit_csv():
    with open(os.path.join(OUT, "speech.controls.csv"), newline="") as f:
        rows = list(csv.reader(f))
    names = [n[:1].lower() + n[1:] for n in rows[0][2:54]]
    return names, [[float(v) for v in r[2:54]] for r in rows[1:]]


def tsv_cues():
    with open(os.path.join(OUT, "speech.tsv")) as f:
        marks = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    return [(float(a[0]), a[1]) for a in marks[:-1]]


def arkit_mesh(names):
    """A grid whose 52 shape keys each move some vertices; jawOpen drops the lower half."""
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=12, y_subdivisions=12, size=2)
    obj = bpy.context.active_object
    obj.name = "Face"
    obj.shape_key_add(name="Basis")
    for k, name in enumerate(names):
        key = obj.shape_key_add(name=name, from_mix=False)
        for i, v in enumerate(key.data):
            if name == "jawOpen":
                if v.co.y < -0.2 and abs(v.co.x) < 0.6:
                    v.co.y -= 0.6
                    v.co.z += 0.2
            elif i % 52 == k:
                v.co.z += 0.05
    return obj


def scene_25fps():
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 25, 1.0
    scene.frame_start = 1
    return scene


def run_ok(what):
    result = bpy.ops.voxface.animate()
    check(result == {"FINISHED"}, f"{what}: the operator returned {result}")


def run_error(what, *words):
    before = len(bpy.data.actions)
    try:
        bpy.ops.voxface.animate()
    except RuntimeError as e:
        message = str(e)
    else:
        fail(f"{what}: no error report")
    for w in words:
        check(w in message, f"{what}: the report '{message.strip()}' does not say '{w}'")
    check(len(bpy.data.actions) == before, f"{what}: an action was made anyway")
    print(f"{what}: reported '{message.strip()}', nothing keyed")


def check_shape_keys(obj, names, values, how, key_for=None):
    scene = bpy.context.scene
    blocks = obj.data.shape_keys.key_blocks
    worst = 0.0
    for f in FRAMES:
        scene.frame_set(f)
        row = values[f - scene.frame_start]
        for i, name in enumerate(names):
            key = (key_for or {}).get(name, name)
            worst = max(worst, abs(blocks[key].value - row[i]))
    check(worst <= TOLERANCE, f"{how}: a keyed shape key is {worst:.2e} from the CSV")
    print(f"{how}: 52 shape keys at frames {FRAMES} within {worst:.1e} of the CLI's ARKit CSV")


def render(path, frame):
    scene = bpy.context.scene
    scene.frame_set(frame)
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    w, h = image.size
    pixels = list(image.pixels)
    bpy.data.images.remove(image)
    return w, h, pixels


def render_open_and_closed(obj, names, values):
    scene = bpy.context.scene
    jaw = names.index("jawOpen")
    rows = range(len(values))
    opened = max(rows, key=lambda r: values[r][jaw]) + scene.frame_start
    closed = min(rows, key=lambda r: values[r][jaw]) + scene.frame_start
    bpy.ops.object.camera_add(location=(0, 0, 6))
    scene.camera = bpy.context.active_object
    bpy.ops.object.light_add(type="SUN", location=(0, 0, 5))
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 4
    scene.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
    scene.render.resolution_x = scene.render.resolution_y = 128
    scene.render.image_settings.file_format = "PNG"
    w, h, a = render(os.path.join(OUT, "open.png"), opened)
    _, _, b = render(os.path.join(OUT, "closed.png"), closed)
    # The mouth region: the lower third of the picture, where jawOpen moves the grid.
    diff = [abs(a[(y * w + x) * 4] - b[(y * w + x) * 4]) for y in range(h // 6, h // 2) for x in range(w // 4, 3 * w // 4)]
    changed = sum(d > 0.05 for d in diff) / len(diff)
    check(changed > 0.05, f"renders: the mouth region of frame {opened} (open) and {closed} (closed) differ in "
                          f"only {changed:.1%} of its pixels")
    print(f"renders: frames {opened} (jawOpen {values[opened - 1][jaw]:.2f}) and {closed} "
          f"({values[closed - 1][jaw]:.2f}) differ in {changed:.0%} of the mouth region's pixels")


def render_head(head, names, values):
    """docs/blender.md's pictures: the imported head at its most open and most closed frames,
    the camera in front of it (glTF's +z, the face's forward, is Blender's -y)."""
    from mathutils import Vector  # noqa: PLC0415 (Blender's)

    scene = bpy.context.scene
    for o in list(bpy.data.objects):
        if o.name in ("Face", "Box"):
            o.hide_render = True
    corners = [head.matrix_world @ Vector(c) for c in head.bound_box]
    center = sum(corners, Vector()) / len(corners)
    size = max(max(c[i] for c in corners) - min(c[i] for c in corners) for i in range(3))
    camera = scene.camera
    camera.location = center + Vector((0, -2.4 * size, 0))
    camera.rotation_euler = (center - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene.render.resolution_x, scene.render.resolution_y = 256, 256
    scene.cycles.samples = 16
    jaw = names.index("jawOpen")
    rows = range(len(values))
    opened = max(rows, key=lambda r: values[r][jaw]) + scene.frame_start
    closed = min(rows, key=lambda r: values[r][jaw]) + scene.frame_start
    w, h, a = render(os.path.join(OUT, "head_open.png"), opened)
    _, _, b = render(os.path.join(OUT, "head_closed.png"), closed)
    diff = [abs(a[(y * w + x) * 4] - b[(y * w + x) * 4]) for y in range(h // 5, h // 2) for x in range(w // 3, 2 * w // 3)]
    changed = sum(d > 0.02 for d in diff) / len(diff)
    check(changed > 0.01, f"head renders: the mouth region differs in only {changed:.1%} of its pixels")
    print(f"head renders: frames {opened} and {closed} differ in {changed:.0%} of the mouth region's pixels")


def silent_wav():
    path = os.path.join(OUT, "silence.wav")
    with wave.open(path, "wb") as w:
        w.setnchannels(1), w.setsampwidth(2), w.setframerate(16000)
        w.writeframes(struct.pack("<h", 0) * 32000)
    return path


def main():
    install()
    import voxface_blender  # noqa: PLC0415 (installed above)
    names, values = arkit_csv()
    scene = scene_25fps()
    s = scene.voxface
    s.sound = SPEECH

    # (a) ARKit shape keys, through the Python bindings, one key renamed and remapped.
    face = arkit_mesh(names)
    face.data.shape_keys.key_blocks["jawOpen"].name = "JawDrop"
    s.target, s.mode = face, "SHAPE_KEYS"
    voxface_blender.ensure_tables(s)
    next(m for m in s.mapping if m.arkit == "jawOpen").shape_key = "JawDrop"
    check(voxface_blender.engine.bindings() is not None, "the voxface Python package does not import in Blender")
    run_ok("bindings")
    check_shape_keys(face, names, values, "bindings", {"jawOpen": "JawDrop"})
    render_open_and_closed(face, names, values)
    # The same through the CLI.
    os.environ["VOXFACE_BLENDER_USE_CLI"] = "1"
    run_ok("cli")
    check_shape_keys(face, names, values, "cli", {"jawOpen": "JawDrop"})
    del os.environ["VOXFACE_BLENDER_USE_CLI"]

    # Saved and reloaded: the mapping and the keys are in the .blend.
    blend = os.path.join(OUT, "keyed.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    bpy.ops.wm.open_mainfile(filepath=blend)
    s = bpy.context.scene.voxface
    face = bpy.data.objects["Face"]
    check(next(m for m in s.mapping if m.arkit == "jawOpen").shape_key == "JawDrop", "the mapping did not survive the reload")
    check_shape_keys(face, names, values, "reloaded", {"jawOpen": "JawDrop"})

    # Bad input: each a report naming the problem, nothing keyed.
    s.model = "/nonexistent/model.vxf"
    run_error("missing model", "/nonexistent/model.vxf")
    s.model = ""
    s.sound = silent_wav()
    run_error("silent sound", "silence.wav", "no speech")
    s.sound = SPEECH
    bpy.ops.mesh.primitive_cube_add()
    other = bpy.context.active_object
    other.name = "Box"
    other.shape_key_add(name="Basis")
    other.shape_key_add(name="smile")
    s.target = other
    run_error("no matching shape keys", "Box", "ARKit")

    # (b) No target: voxface's head, imported with its animation.
    s.target = None
    before = set(bpy.data.objects)
    run_ok("head")
    heads = [o for o in bpy.data.objects if o not in before and o.type == "MESH" and o.data.shape_keys]
    check(len(heads) == 1, f"head: {len(heads)} meshes with shape keys imported")
    action = heads[0].data.shape_keys.animation_data.action if heads[0].data.shape_keys.animation_data else None
    check(action is not None and action.frame_range[1] > 200, "head: imported without its animation")
    print(f"head: {heads[0].name} imported, {len(heads[0].data.shape_keys.key_blocks) - 1} shape keys, "
          f"animated to frame {action.frame_range[1]:.0f}")
    render_head(heads[0], names, values)

    # (c) A 2D rig: one action per mouth shape, each posing the rig's "mouth" property.
    bpy.ops.mesh.primitive_plane_add()
    rig = bpy.context.active_object
    rig.name = "Mouth2D"
    rig["mouth"] = 0.0
    letters = "ABCDEFGHX"
    for slot in s.shape_actions:
        pose = bpy.data.actions.new("mouth_" + slot.shape)
        pose.fcurves.new('["mouth"]').keyframe_points.insert(1, float(letters.index(slot.shape)))
        slot.action = pose
    s.target, s.mode = rig, "MOUTH_SHAPES"
    # The sound as the sequencer's selected strip this time, from the scene's first frame.
    scene = bpy.context.scene
    scene.sequence_editor_create()
    strip = scene.sequence_editor.sequences.new_sound("speech", SPEECH, 1, scene.frame_start)
    scene.sequence_editor.active_strip = strip
    s.sound, s.use_strip = "", True
    run_ok("2d rig")
    cues = tsv_cues()
    fps = 25
    for f in FRAMES:
        bpy.context.scene.frame_set(f)
        starts = [(round(t * fps) + bpy.context.scene.frame_start, shape) for t, shape in cues]
        shape = [sh for start, sh in starts if start <= f][-1]
        got = rig["mouth"]
        check(abs(got - letters.index(shape)) <= TOLERANCE, f"2d rig: frame {f} holds pose {got}, the cue says {shape}")
    print(f"2d rig: the poses at frames {FRAMES} are the TSV's cues")
    print("PASS")


main()
