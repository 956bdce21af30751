"""voxface for the add-on, without bpy: animate a sound through the Python bindings when they
import, else through the `voxface` command line, and hand back what the add-on keys: the 52 ARKit
blendshapes per frame at the model's rate, Rhubarb's timed mouth cues and, when asked, the textured
3D head as a .glb. Every failure is a VoxfaceError with one line naming the file and the problem."""
import csv
import os
import shutil
import subprocess
import tempfile


class VoxfaceError(Exception):
    """One line for the user: what failed and why."""


class Result:
    """fps: the motion's frame rate; names: the 52 ARKit names; values: T rows of 52 weights in
    [0, 1]; cues: [(start s, end s, letter)]; head: the .glb written, or None."""

    def __init__(self, fps, names, values, cues, head=None):
        self.fps, self.names, self.values, self.cues, self.head = fps, names, values, cues, head

    @property
    def silent(self):
        """No cue but X (Rhubarb's rest shape): the sound holds no speech the model hears."""
        return all(shape == "X" for _, _, shape in self.cues)


def bindings():
    """The voxface module, or None when the bindings are not importable from this Python."""
    try:
        import voxface  # noqa: PLC0415 (optional)
    except ImportError:
        return None
    return voxface


def find_cli(given=""):
    """The voxface command: `given`, else $VOXFACE_CLI, else `voxface` on the PATH; None if none."""
    for candidate in (given, os.environ.get("VOXFACE_CLI", ""), shutil.which("voxface") or ""):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    return None


def check_inputs(sound, model):
    if not sound:
        raise VoxfaceError("no sound chosen: pick a file, or a sound strip in the sequencer")
    if not os.path.isfile(sound):
        raise VoxfaceError(f"{sound}: no such sound file")
    if model and not os.path.isfile(model):
        raise VoxfaceError(f"{model}: no such model file (a .vxf from voxface train; empty: the embedded model)")


def animate(sound, model="", head=None, progress=None, cli=""):
    """Animates `sound` with `model` (a .vxf path; "" the embedded default model). `head`: a .glb
    path to write the textured head with its animation to. `progress(fraction)` is told how far it
    has got (bindings only). VOXFACE_BLENDER_USE_CLI=1 takes the CLI even where the bindings
    import. Raises VoxfaceError."""
    check_inputs(sound, model)
    module = None if os.environ.get("VOXFACE_BLENDER_USE_CLI") == "1" else bindings()
    if module is not None:
        return _with_bindings(module, sound, model, head, progress)
    command = find_cli(cli)
    if command is None:
        raise VoxfaceError("voxface is not installed for Blender's Python (pip install .) and no voxface command "
                           "was found (set its path in the add-on's preferences, or VOXFACE_CLI)")
    return _with_cli(command, sound, model, head)


def _with_bindings(voxface, sound, model, head, progress):
    stages = {}

    def told(stage, unit, done, total):
        # Each stage's share, in the order they come (analysis, phones, synthesis).
        if total > 0 and progress is not None:
            stages[stage] = done / total
            progress(min(1.0, sum(stages.values()) / 3.0))

    try:
        m = voxface.Model.load(model) if model else voxface.Model.default()
        motion = m.animate(sound, progress=told)
        if head:
            motion.save(head, model=m, audio=sound)
    except voxface.Error as e:
        raise VoxfaceError(str(e)) from None
    values = [list(map(float, row)) for row in motion.blendshapes]
    return Result(motion.fps, list(motion.blendshape_names), values, [tuple(c) for c in motion.mouth_cues],
                  head if head else None)


def _arkit_name(live_link_name):
    """Live Link Face's PascalCase column ("JawOpen") as the ARKit name ("jawOpen")."""
    return live_link_name[:1].lower() + live_link_name[1:]


def _with_cli(command, sound, model, head):
    with tempfile.TemporaryDirectory(prefix="voxface-blender-") as work:
        controls, visemes, cues = (os.path.join(work, n) for n in ("x.controls.csv", "x.visemes.csv", "x.tsv"))
        argv = [command, "-q", "animate", sound, "-o", controls, "-o", visemes, "-o", cues]
        if model:
            argv += ["--model", model]
        if head:
            argv += ["-o", head]
        done = subprocess.run(argv, capture_output=True, text=True)
        if done.returncode != 0:
            lines = [line for line in done.stderr.splitlines() if line.strip()]
            raise VoxfaceError(lines[-1] if lines else f"voxface animate exited {done.returncode}")
        with open(controls, newline="") as f:
            rows = list(csv.reader(f))
        names = [_arkit_name(n) for n in rows[0][2:54]]
        values = [[float(v) for v in row[2:54]] for row in rows[1:]]
        # The frames' times (frame,time,...) give the model's rate.
        with open(visemes, newline="") as f:
            times = [float(row[1]) for row in list(csv.reader(f))[1:3]]
        fps = 1.0 / (times[1] - times[0]) if len(times) == 2 and times[1] > times[0] else 25.0
        with open(cues) as f:
            marks = [line.rstrip("\n").split("\t") for line in f if line.strip()]
        # Rhubarb's TSV: each line a cue's start and shape; the last line the end, a closed mouth.
        timed = [(float(a[0]), float(b[0]), a[1]) for a, b in zip(marks, marks[1:])]
    return Result(fps, names, values, timed, head if head else None)
