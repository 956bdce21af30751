"""A documented line's words -> the argv that runs it: placeholders (AUDIO, VIDEO, MODEL, OUT,
FILE, G, DEG, ...) become real inputs, fresh output names or values, and the outputs the run must
leave are listed. What a placeholder stands for is read from the flag before it: the same `FILE`
is a tracks file after `--tracks` and a transcript after `--transcripts`."""
import re

from synopsis import ELIDED

OUTPUT_FLAGS = {"-o", "--output", "--report", "--overlay", "--out", "--checkpoint"}
# Outputs that are folders: a placeholder there gets a fresh name (no extension).
OUTPUT_DIR_FLAGS = {"--out", "--checkpoint"}
# Values for placeholders of numbers, each valid and not the default, so the flag does something.
VALUES = {
    "--gain": "1.5", "--velocity-weight": "2", "--warp": "0.96", "--yaw": "15", "--phonetic-weight": "0.5",
    "--size": "320x256", "--seed": "2", "--states": "16", "--period": "40", "--frames": "50",
    "--augment": "speed=1.1",
    # live: a receiver's address (UDP: nobody need listen), any free port for the page.
    "--osc": "127.0.0.1:39540", "--serve": "0",
}
# `voxface live --input DEVICE:NAME`: a capture device every machine has, FFmpeg's generated one.
LIVE_DEVICE = "lavfi:sine=frequency=220:sample_rate=16000:duration=1"
AUDIO_EXT = (".wav", ".flac", ".mp3", ".ogg")
VIDEO_EXT = (".mpg", ".mp4", ".avi", ".mov", ".mkv")
# The videos each command's VIDEO placeholders take, in order: train learns from clip1 and clip2
# (as the small model for eval did), eval scores clip3 then clip2.
VIDEO_POOL = {"eval": ["clip3", "clip2"]}
DEFAULT_POOL = ["clip1", "clip2"]


def is_placeholder(word):
    """OUT, OUT.json, ADAPTED.vxf, DIR, G, WxH, HOST:PORT: capitals before any extension."""
    return word in ("WxH", "HOST:PORT") or bool(re.match(r"^[A-Z][A-Z0-9_]*(\.[\w.]+)?$", word))


class Resolved:
    def __init__(self):
        self.argv = []
        self.outputs = []      # (path relative to the run folder, is a folder)
        self.links = {}        # name in the run folder -> prepared input
        self.dirs = {}         # a placeholder given as an output folder -> its name here
        self.problems = []     # placeholders the test cannot fill: reported as failures


def classify(help_, words):
    """(word, role, flag): role is 'flag', 'value', 'positional' or 'unknown' (an unknown flag)."""
    out, i = [], 0
    while i < len(words):
        w = words[i]
        f = help_.flag(w) if w.startswith("-") and w != "-" else None
        if f is None and w.startswith("-") and w != "-":
            out.append((w, "unknown", None))
        elif f is not None:
            out.append((w, "flag", f))
            if f.takes_value and "=" not in w:
                j = i + 1
                while j < len(words) and (j == i + 1 or f.multi) and not (words[j].startswith("-") and words[j] != "-"):
                    out.append((words[j], "value", w))
                    j += 1
                i = j - 1
        else:
            out.append((w, "positional", None))
        i += 1
    return out


class Resolver:
    def __init__(self, inputs):
        self.inputs = inputs
        self.counter = 0

    def _fresh(self, stem, ext):
        self.counter += 1
        return f"{stem}{self.counter}{ext}"

    def _output(self, r, flag, word, command, words):
        batch = "--batch" in words and flag in ("-o", "--output")  # -o is the batch's folder
        if not is_placeholder(word) and word != ELIDED:
            r.outputs.append((word, flag in OUTPUT_DIR_FLAGS or batch))
            return word
        stem, _, ext = word.partition(".")
        ext = "." + ext if ext else ""
        if flag in OUTPUT_DIR_FLAGS or batch:
            name = self._fresh(stem.lower(), "")
            r.dirs[word] = name
            r.outputs.append((name, True))
            return name
        if not ext:
            if stem == "MODEL" or command in ("train", "adapt"):
                ext = ".vxf"
            elif command == "lipsync":
                fmt = next((words[k + 1] for k in range(len(words) - 1) if words[k] in ("-f", "--exportFormat")), "tsv")
                ext = "." + fmt
            else:
                ext = {"animate": ".json", "live": ".jsonl"}.get(command, ".csv")
        name = self._fresh(stem.lower(), ext)
        r.outputs.append((name, False))
        return name

    def _input_value(self, r, flag, word, command, index):
        inp = self.inputs
        if flag == "--model":
            target = inp.small_model() if command == "eval" else inp.default_model
            return str(target) if is_placeholder(word) else None  # else a model made earlier in its block
        keys = VIDEO_POOL.get(command, DEFAULT_POOL)
        if flag == "--tracks":  # eval's: the tracks of the small model's tracker
            tracker = "mesh" if command == "eval" else "dlib"
            return str(inp.tracks(keys[index % len(keys)], tracker)) if is_placeholder(word) else None
        if flag in ("--transcripts", "--transcript", "-d", "--dialogFile"):
            key = keys[index % len(keys)] if command == "eval" else "speech"
            return str(inp.transcript(key)) if is_placeholder(word) else None
        if flag == "--init":
            r.links[word] = inp.init_points()
            return word
        if flag == "--batch":  # a list file, or a folder when the doc writes one (`dialogue/`)
            target = inp.batch(folder=word.endswith("/") or "." not in word)
            if is_placeholder(word):
                return str(target)
            r.links[word.rstrip("/")] = target
            return word
        if flag == "--input" and command == "live":
            if word == "DEVICE:NAME":
                return LIVE_DEVICE
            if word == "-":
                return word  # stdin: the runner pipes raw PCM in
            if is_placeholder(word):
                return str(inp.audio("speech"))
            r.links[word] = inp.audio("speech")
            return word
        return None

    def resolve(self, help_, path, prefix, words):
        """prefix: the binary and command path words, kept; words: the command's own words."""
        r = Resolved()
        r.argv = list(prefix)
        command = path[0] if path else ""
        audio_i = video_i = 0
        per_flag = {}
        roles = classify(help_, words)
        for word, role, flag in roles:
            if role in ("flag", "unknown"):
                r.argv.append(word)
                continue
            if role == "value":
                index = per_flag.get(flag, 0)
                per_flag[flag] = index + 1
                f = help_.flag(flag)
                if flag in OUTPUT_FLAGS:
                    r.argv.append(self._output(r, flag, word, command, words))
                    continue
                value = self._input_value(r, flag, word, command, index)
                if value is None and word == ELIDED:
                    value = f.default if f is not None else None
                    if value is None:
                        r.problems.append(f"{flag} ...: no default to stand for the value the doc leaves out")
                        value = ""
                elif value is None and is_placeholder(word) and not (f is not None and f.default == word):
                    value = VALUES.get(flag) or (f.default if f is not None else None)
                    if value is None:
                        r.problems.append(f"{flag} {word}: no value for this placeholder")
                        value = word
                r.argv.append(word if value is None else value)
                continue
            # A positional: audio or video, by name or by extension.
            stem = word.split(".")[0]
            if stem in ("AUDIO", "INPUT") or word.lower().endswith(AUDIO_EXT):
                key = "speech" if audio_i == 0 else "clip1"
                audio_i += 1
                if is_placeholder(word):
                    r.argv.append(str(self.inputs.audio(key)))
                else:
                    r.links[word] = self.inputs.audio(key)
                    r.argv.append(word)
            elif stem == "VIDEO" or word.lower().endswith(VIDEO_EXT):
                keys = VIDEO_POOL.get(command, DEFAULT_POOL)
                target = self.inputs.video(keys[video_i % len(keys)])
                video_i += 1
                if is_placeholder(word):
                    r.argv.append(str(target))
                else:
                    r.links[word] = target
                    r.argv.append(word)
            else:
                if is_placeholder(word):
                    r.problems.append(f"{word}: no input for this placeholder")
                r.argv.append(word)
        return r
