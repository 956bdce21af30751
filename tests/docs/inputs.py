"""Real small inputs for the documented command lines' placeholders, made by the tools the project
installs (scripts/install-deps): speech from espeak-ng, and videos of a face that speaks it from
voxface itself (`voxface animate x.wav -o x.mp4`: the default model's speaker, a real photo,
warped, with the sound muxed), so tracking, training and evaluation run without ../shared. Their
tracks, transcripts and a frame-0 points file come from the same videos; MODEL is the embedded
default model's file (models/default.vxf) or, for eval, a model trained here on two of the
videos (eval re-tracks a model's training clips for its baselines)."""
import json
import os
import pathlib
import shutil
import subprocess
import time

# GRID-like sentences of about 2 s (espeak-ng, 150 words a minute): long enough for adapt's 2 s
# of voiced speech over two of them, short enough that the ~150 runs stay within CI's minutes.
SENTENCES = {
    "speech": "Place blue at F two now, please.",
    "clip1": "Lay green with S eight again.",
    "clip2": "Set white by J one soon.",
    "clip3": "Bin red in Q four now.",
}


class SetupError(Exception):
    pass


def _run(argv, cwd, log):
    t = time.monotonic()
    r = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=300)
    log(f"  setup: {' '.join(map(str, argv))} -> exit {r.returncode} ({time.monotonic() - t:.1f} s)")
    if r.returncode != 0:
        raise SetupError(f"{' '.join(map(str, argv))}: exit {r.returncode}: {(r.stderr or r.stdout).strip()[-400:]}")


class Inputs:
    def __init__(self, voxface, source, work, log):
        self.voxface, self.log = voxface, log
        self.dir = pathlib.Path(work) / "inputs"
        self.dir.mkdir(parents=True, exist_ok=True)
        self.default_model = pathlib.Path(source) / "models" / "default.vxf"
        if not self.default_model.is_file():
            raise SetupError(f"{self.default_model}: missing (the embedded default model's file)")
        if shutil.which("espeak-ng") is None:
            raise SetupError("espeak-ng not found: run scripts/install-deps")
        self._made = set()

    def path(self, name):
        return self.dir / name

    def audio(self, key):
        p = self.path(f"{key}.wav")
        if key not in self._made:
            _run(["espeak-ng", "-v", "en", "-s", "150", "-w", p, SENTENCES[key]], self.dir, self.log)
            self._made.add(key)
        return p

    def raw(self, key, encoding="s16le", rate=16000, channels=1):
        """The speech as raw PCM, what `voxface live` reads on stdin."""
        p = self.path(f"{key}.{encoding}.{rate}.{channels}.raw")
        if not p.exists():
            _run(["ffmpeg", "-loglevel", "error", "-y", "-i", self.audio(key), "-f", encoding, "-ar", str(rate),
                  "-ac", str(channels), p], self.dir, self.log)
        return p

    def video(self, key):
        p = self.path(f"{key}.mp4")
        if p.name not in self._made:
            _run([self.voxface, "-q", "animate", self.audio(key), "-o", p], self.dir, self.log)
            self._made.add(p.name)
        return p

    def tracks(self, key, tracker="dlib"):
        p = self.path(f"{key}.{tracker}.tracks.csv")
        if p.name not in self._made:
            _run([self.voxface, "-q", "track", self.video(key), "--tracker", tracker, "-o", p], self.dir, self.log)
            self._made.add(p.name)
        return p

    def batch(self, folder):
        """A batch's inputs (animate/lipsync --batch): a folder of two recordings, or a list file
        naming them."""
        d = self.path("batch")
        if "batch" not in self._made:
            d.mkdir(exist_ok=True)
            for key in ("speech", "clip1"):
                target = d / f"{key}.wav"
                if not target.exists():
                    shutil.copyfile(self.audio(key), target)
            # Absolute: the list is linked into each run's folder, and relative paths are the list's.
            (self.dir / "batch.txt").write_text(f"{d / 'speech.wav'}\n{d / 'clip1.wav'}\n")
            self._made.add("batch")
        return d if folder else self.dir / "batch.txt"

    def transcript(self, key):
        p = self.path(f"{key}.txt")
        p.write_text(SENTENCES[key] + "\n")
        return p

    def init_points(self):
        """A `--init points.json` for the mesh tracker: frame 0's positions of a few template
        points, from the mesh's own tracks of the same video."""
        p = self.path("init_points.json")
        if p.name not in self._made:
            mesh = self.path("clip1.mesh.json")
            _run([self.voxface, "-q", "track", self.video("clip1"), "--tracker", "mesh", "-o", mesh], self.dir, self.log)
            t = json.loads(mesh.read_text())
            names, f0 = t["points"], t["frames"][0]
            wanted = [n for n in ("nose_tip", "mouth_l", "mouth_r", "chin") if n in names]
            if not wanted:
                raise SetupError(f"{mesh}: none of nose_tip, mouth_l, mouth_r, chin among {names}")
            p.write_text(json.dumps({n: [f0["x"][names.index(n)], f0["y"][names.index(n)]] for n in wanted}))
            self._made.add(p.name)
        return p

    def small_model(self):
        """A model of clip1 and clip2, for eval. Its baselines re-track the model's training clips
        with its tracker and learn from their audio copies, so it is trained on the mesh's tracks
        (a fifth of dlib's time) without copies: eval's own flags run the same either way."""
        p = self.path("small.vxf")
        if p.name not in self._made:
            _run([self.voxface, "-q", "train", self.video("clip1"), self.video("clip2"), "--tracker", "mesh",
                  "--augment", "none", "-o", p], self.dir, self.log)
            self._made.add(p.name)
        return p


def link(target, name, cwd):
    """`name` in the run's folder, pointing at a prepared input (replacing an older link)."""
    dest = pathlib.Path(cwd) / name
    if dest.is_symlink() or dest.exists():
        if dest.is_symlink() and os.readlink(dest) == str(target):
            return dest
        dest.unlink()
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.symlink_to(target)
    return dest


def grid_subset(shared, work, count=5):
    """A stand-in for ../shared with the first `count` GRID s1 clips (by name), so a documented
    80/20 split of the 100 clips runs as a 4/1 split with the same command lines."""
    videos = sorted((pathlib.Path(shared) / "data" / "grid-s1" / "video").glob("*.mpg"))
    if len(videos) < count:
        raise SetupError(f"{shared}/data/grid-s1/video: {len(videos)} clips, {count} needed")
    view = pathlib.Path(work) / "shared-subset"
    for v in videos[:count]:
        link(v.resolve(), v.name, view / "data" / "grid-s1" / "video")
    credit = pathlib.Path(shared) / "data" / "grid-s1" / "ATTRIBUTION.md"
    if credit.is_file():
        link(credit.resolve(), "ATTRIBUTION.md", view / "data" / "grid-s1")
    return view
