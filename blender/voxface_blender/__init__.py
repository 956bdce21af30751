"""voxface in Blender (docs/blender.md): a panel in the 3D view's sidebar that animates a sound
(a file, or the sequencer's selected sound strip) with a voxface model and keys the result: the
ARKit-named shape keys of a mesh (through a mapping saved in the .blend), the poses of a 2D rig's
mouth-shape actions (Rhubarb's A-H, X), or, with no target, voxface's textured 3D head imported
with its animation. The work runs in a background thread with a progress bar; errors are reports,
and nothing is keyed when anything fails."""
import os
import tempfile
import threading

import bpy
from bpy.props import BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty, StringProperty

from . import engine, keying

bl_info = {
    "name": "voxface lip sync",
    "author": "voxface",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > voxface",
    "description": "Facial animation and lip sync from speech audio (voxface, Brand & Shan TR-98-20)",
    "category": "Animation",
}

ARKIT_NAMES = (
    "eyeBlinkLeft eyeLookDownLeft eyeLookInLeft eyeLookOutLeft eyeLookUpLeft eyeSquintLeft eyeWideLeft "
    "eyeBlinkRight eyeLookDownRight eyeLookInRight eyeLookOutRight eyeLookUpRight eyeSquintRight eyeWideRight "
    "jawForward jawRight jawLeft jawOpen mouthClose mouthFunnel mouthPucker mouthRight mouthLeft mouthSmileLeft "
    "mouthSmileRight mouthFrownLeft mouthFrownRight mouthDimpleLeft mouthDimpleRight mouthStretchLeft "
    "mouthStretchRight mouthRollLower mouthRollUpper mouthShrugLower mouthShrugUpper mouthPressLeft mouthPressRight "
    "mouthLowerDownLeft mouthLowerDownRight mouthUpperUpLeft mouthUpperUpRight browDownLeft browDownRight "
    "browInnerUp browOuterUpLeft browOuterUpRight cheekPuff cheekSquintLeft cheekSquintRight noseSneerLeft "
    "noseSneerRight tongueOut").split()


class VoxfaceMapping(bpy.types.PropertyGroup):
    arkit: StringProperty(name="ARKit", description="The ARKit blendshape voxface drives")
    shape_key: StringProperty(name="Shape key", description="The target's shape key it keys (empty: none)")


class VoxfaceShapeAction(bpy.types.PropertyGroup):
    shape: StringProperty(name="Shape")
    action: PointerProperty(name="Action", type=bpy.types.Action,
                            description="The pose this mouth shape is (its keys at its first frame)")


class VoxfaceSettings(bpy.types.PropertyGroup):
    sound: StringProperty(name="Sound", subtype="FILE_PATH", description="Speech audio (WAV, FLAC, MP3, a video's sound)")
    use_strip: BoolProperty(name="Sequencer strip", description="Use the sequencer's selected sound strip, keyed from its start")
    model: StringProperty(name="Model", subtype="FILE_PATH",
                          description="A .vxf model from voxface train (empty: the embedded default model)")
    mode: EnumProperty(name="Keys", items=[
        ("SHAPE_KEYS", "ARKit shape keys", "The 52 ARKit blendshapes onto the target mesh's shape keys"),
        ("MOUTH_SHAPES", "Mouth shapes (2D)", "Rhubarb's mouth shapes A-H, X as the poses of one action each"),
    ])
    target: PointerProperty(name="Target", type=bpy.types.Object,
                            description="The mesh or rig to key (none: import voxface's 3D head with its animation)")
    mapping: CollectionProperty(type=VoxfaceMapping)
    mapping_index: IntProperty()
    shape_actions: CollectionProperty(type=VoxfaceShapeAction)
    progress: FloatProperty(name="Progress", min=0, max=1, subtype="FACTOR")
    running: BoolProperty()


class VoxfacePreferences(bpy.types.AddonPreferences):
    bl_idname = __name__
    cli: StringProperty(name="voxface command", subtype="FILE_PATH",
                        description="Used when the voxface Python package is not importable (empty: voxface on the PATH)")

    def draw(self, context):
        self.layout.prop(self, "cli")


def ensure_tables(settings):
    """The mapping (every ARKit name to a shape key of the same name) and the nine shape slots."""
    if len(settings.mapping) == 0:
        for name in ARKIT_NAMES:
            item = settings.mapping.add()
            item.arkit = item.shape_key = name
    if len(settings.shape_actions) == 0:
        for letter in keying.MOUTH_SHAPES:
            settings.shape_actions.add().shape = letter


def cli_path(context):
    addon = context.preferences.addons.get(__name__)
    return addon.preferences.cli if addon else ""


class Job:
    """One animation: what the sound, model and target are, checked before any work starts."""

    def __init__(self, context):
        scene = context.scene
        s = scene.voxface
        ensure_tables(s)
        self.scene, self.settings, self.start = scene, s, scene.frame_start
        if s.use_strip:
            strip = scene.sequence_editor.active_strip if scene.sequence_editor else None
            if strip is None or strip.type != "SOUND":
                raise engine.VoxfaceError("no sound strip is selected in the sequencer")
            self.sound = bpy.path.abspath(strip.sound.filepath)
            self.start = int(strip.frame_start)
        else:
            self.sound = bpy.path.abspath(s.sound) if s.sound else ""
        self.model = bpy.path.abspath(s.model) if s.model else ""
        engine.check_inputs(self.sound, self.model)
        self.mapping = [(m.arkit, m.shape_key) for m in s.mapping]
        self.actions = {a.shape: a.action for a in s.shape_actions}
        self.target, self.mode = s.target, s.mode
        if self.target is not None and self.mode == "SHAPE_KEYS":
            keying.check_shape_keys(self.target, self.mapping)  # before the work, not after it
        self.cli = cli_path(context)
        self.head = os.path.join(tempfile.mkdtemp(prefix="voxface-head-"), "voxface_head.glb") if self.target is None else None
        self.name = "voxface " + os.path.basename(self.sound)

    def run(self, progress=None):
        return engine.animate(self.sound, self.model, self.head, progress, self.cli)

    def apply(self, result):
        """Keys the result (main thread). Returns a one-line summary."""
        if result.silent:
            raise engine.VoxfaceError(f"{self.sound}: no speech heard (silence, or too quiet): nothing keyed")
        fps = keying.scene_fps(self.scene)
        if self.target is None:
            return self._import_head(result)
        if self.mode == "SHAPE_KEYS":
            action = keying.key_blendshapes(self.target, result, self.mapping, fps, self.start, self.name)
            return f"keyed {len(action.fcurves)} shape keys of {self.target.name}, {len(result.values)} frames"
        keying.key_mouth_shapes(self.target, result.cues, self.actions, fps, self.start, self.name)
        return f"keyed {len(result.cues)} mouth cues onto {self.target.name}"

    def _import_head(self, result):
        # Debian 12's Blender 3.4 runs on the system's numpy 1.24, which removed np.bool, and its
        # glTF importer still uses it on meshes with normals (Blender's own 3.4 builds bundle
        # numpy 1.23, where it is the builtin bool): restoring that alias imports as they do.
        import numpy  # noqa: PLC0415 (Blender ships it)
        if "bool" not in numpy.__dict__:
            numpy.bool = bool
        before = set(bpy.data.objects)
        bpy.ops.import_scene.gltf(filepath=result.head)
        new = [o for o in bpy.data.objects if o not in before]
        heads = [o for o in new if o.type == "MESH" and o.data.shape_keys is not None]
        if not heads:
            raise engine.VoxfaceError(f"{result.head}: the imported head has no shape keys")
        return f"imported voxface's head ({heads[0].name}) with its animation"


class VOXFACE_OT_animate(bpy.types.Operator):
    """Animate the sound with voxface and key the target"""

    bl_idname = "voxface.animate"
    bl_label = "Animate"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        # From a script (or the test): all at once.
        try:
            job = Job(context)
            self.report({"INFO"}, job.apply(job.run()))
        except (engine.VoxfaceError, keying.KeyingError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}

    def invoke(self, context, event):
        # From the panel: the work in a thread (the bindings release the GIL), the keying back here.
        try:
            self._job = Job(context)
        except (engine.VoxfaceError, keying.KeyingError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self._done, self._result, self._error = threading.Event(), None, None
        settings = context.scene.voxface
        settings.running, settings.progress = True, 0.0

        def work():
            try:
                self._result = self._job.run(lambda f: setattr(self, "_fraction", f))
            except engine.VoxfaceError as e:
                self._error = str(e)
            except Exception as e:  # noqa: BLE001 (a report, not a traceback)
                self._error = f"voxface: {e}"
            self._done.set()

        self._fraction = 0.0
        threading.Thread(target=work, daemon=True).start()
        self._timer = context.window_manager.event_timer_add(0.1, window=context.window)
        context.window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        settings = context.scene.voxface
        settings.progress = self._fraction
        for area in context.screen.areas if context.screen else []:
            if area.type == "VIEW_3D":
                area.tag_redraw()
        if not self._done.is_set():
            return {"PASS_THROUGH"}
        context.window_manager.event_timer_remove(self._timer)
        settings.running, settings.progress = False, 1.0
        if self._error:
            self.report({"ERROR"}, self._error)
            return {"CANCELLED"}
        try:
            self.report({"INFO"}, self._job.apply(self._result))
        except (engine.VoxfaceError, keying.KeyingError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class VOXFACE_OT_reset_mapping(bpy.types.Operator):
    """Map every ARKit blendshape to the shape key of the same name again"""

    bl_idname = "voxface.reset_mapping"
    bl_label = "Reset mapping"

    def execute(self, context):
        s = context.scene.voxface
        s.mapping.clear()
        ensure_tables(s)
        return {"FINISHED"}


class VOXFACE_UL_mapping(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        row = layout.row(align=True)
        row.label(text=item.arkit)
        target = context.scene.voxface.target
        if target is not None and target.type == "MESH" and target.data.shape_keys is not None:
            row.prop_search(item, "shape_key", target.data.shape_keys, "key_blocks", text="")
        else:
            row.prop(item, "shape_key", text="")


class VIEW3D_PT_voxface(bpy.types.Panel):
    bl_label = "voxface"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "voxface"

    def draw(self, context):
        s = context.scene.voxface
        layout = self.layout
        layout.prop(s, "use_strip")
        if not s.use_strip:
            layout.prop(s, "sound")
        layout.prop(s, "model")
        layout.prop(s, "target")
        if s.target is not None:
            layout.prop(s, "mode", expand=True)
            if s.mode == "SHAPE_KEYS":
                layout.template_list("VOXFACE_UL_mapping", "", s, "mapping", s, "mapping_index", rows=4)
                layout.operator("voxface.reset_mapping")
            else:
                for slot in s.shape_actions:
                    layout.prop(slot, "action", text=slot.shape)
        if s.running:
            layout.prop(s, "progress", slider=True)
        else:
            layout.operator("voxface.animate", icon="PLAY")


classes = (VoxfaceMapping, VoxfaceShapeAction, VoxfaceSettings, VoxfacePreferences, VOXFACE_OT_animate,
           VOXFACE_OT_reset_mapping, VOXFACE_UL_mapping, VIEW3D_PT_voxface)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.voxface = PointerProperty(type=VoxfaceSettings)


def unregister():
    del bpy.types.Scene.voxface
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
