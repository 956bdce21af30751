"""Keying voxface's motion onto Blender data: ARKit weights onto a mesh's shape keys (by name, or
through the user's mapping), Rhubarb's mouth cues onto a 2D rig as the poses of one action per
shape, each into a new action that is removed again if anything fails (no half-keyed action).
Frame f of the scene is at (f - start) / scene fps seconds; the weights are interpolated linearly
between the motion's frames, which sit at t * model fps."""
import math

import bpy

MOUTH_SHAPES = "ABCDEFGHX"  # Rhubarb's nine, A-H and X (rest)


class KeyingError(Exception):
    """One line for the user."""


def scene_fps(scene):
    return scene.render.fps / scene.render.fps_base


def _weight_at(values, column, x):
    """values[row][column] at fractional row x, linear between rows, held past the ends."""
    if x <= 0:
        return values[0][column]
    last = len(values) - 1
    if x >= last:
        return values[last][column]
    i = int(math.floor(x))
    a = x - i
    return values[i][column] * (1 - a) + values[i + 1][column] * a


def matched_shape_keys(obj, mapping):
    """[(ARKit name, shape key name)] for the mapping's entries the object has a shape key for."""
    if obj is None or obj.type != "MESH" or obj.data.shape_keys is None:
        return []
    blocks = obj.data.shape_keys.key_blocks
    return [(arkit, key) for arkit, key in mapping if key and key in blocks]


def check_shape_keys(obj, mapping):
    """The mapped (ARKit name, shape key) pairs of `obj`; KeyingError when there are none."""
    pairs = matched_shape_keys(obj, mapping)
    if not pairs:
        raise KeyingError(f"{obj.name}: no shape key named as an ARKit blendshape (jawOpen, mouthClose, ...) "
                          "or as the mapping gives: add them, or edit the mapping")
    return pairs


def _curve(action, path, index, points, interpolation):
    """An f-curve of `action` through (frame, value) `points`; interpolation 0 CONSTANT, 1 LINEAR."""
    curve = action.fcurves.new(data_path=path, index=index, action_group="voxface")
    curve.keyframe_points.add(len(points))
    curve.keyframe_points.foreach_set("co", [v for p in points for v in p])
    curve.keyframe_points.foreach_set("interpolation", [interpolation] * len(points))
    curve.update()


def key_blendshapes(obj, result, mapping, fps, start, name):
    """Keys every mapped shape key of `obj` at each scene frame the sound spans; returns the action."""
    pairs = check_shape_keys(obj, mapping)
    column = {n: i for i, n in enumerate(result.names)}
    frames = int(math.ceil(len(result.values) / result.fps * fps))
    action = bpy.data.actions.new(name)
    try:
        for arkit, key in pairs:
            if arkit not in column:
                continue
            points = [(start + k, _weight_at(result.values, column[arkit], k / fps * result.fps)) for k in range(frames)]
            _curve(action, f'key_blocks["{key}"].value', 0, points, 1)
        keys = obj.data.shape_keys
        if keys.animation_data is None:
            keys.animation_data_create()
        keys.animation_data.action = action
    except Exception:
        bpy.data.actions.remove(action)
        raise
    return action


def _pose(action):
    """{(data path, index): value} of an action at its first frame: the pose it holds."""
    first = action.frame_range[0]
    return {(c.data_path, c.array_index): c.evaluate(first) for c in action.fcurves}


def key_mouth_shapes(obj, cues, actions, fps, start, name):
    """Keys `obj` with the pose of the action for each cue's shape at the cue's first frame, held
    (constant interpolation) until the next: Rhubarb's Blender add-on's way with 2D rigs.
    `actions`: {letter: bpy.types.Action}."""
    if obj is None:
        raise KeyingError("mouth shapes need a target: the rig whose actions are the shapes")
    used = sorted({shape for _, _, shape in cues}, key=MOUTH_SHAPES.index)
    missing = [s for s in used if actions.get(s) is None]
    if missing:
        raise KeyingError(f"{obj.name}: no action for mouth shape{'s' if len(missing) > 1 else ''} "
                          f"{', '.join(missing)} (set one per shape)")
    poses = {s: _pose(actions[s]) for s in used}
    channels = sorted({ch for p in poses.values() for ch in p})
    if not channels:
        raise KeyingError(f"{obj.name}: the shapes' actions key nothing")
    # One key per frame: a cue shorter than a frame gives way to the next one on the same frame.
    at = {}
    for begin, _, shape in cues:
        at[start + int(round(begin * fps))] = shape
    action = bpy.data.actions.new(name)
    try:
        for path, index in channels:
            points = [(f, poses[s][(path, index)]) for f, s in sorted(at.items()) if (path, index) in poses[s]]
            if points:
                _curve(action, path, index, points, 0)
        if obj.animation_data is None:
            obj.animation_data_create()
        obj.animation_data.action = action
    except Exception:
        bpy.data.actions.remove(action)
        raise
    return action
