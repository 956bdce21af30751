"""Running a command line and judging what it did.

A run passes when it exits 0, leaves every output it names (an output folder with the files the
doc says are in it) and prints no NaN or Inf; a marked error example passes when it exits with
the documented status, one line on stderr containing the documented text, and no output."""
import os
import pathlib
import re
import resource
import signal
import subprocess
import time

from resolve import classify

RUN_TIMEOUT_S = 240


class Outcome:
    def __init__(self):
        self.failures = []  # one line each
        self.runs = 0
        self.seconds = 0.0


def cpu_seconds():
    """CPU time of every finished child so far: what the runs cost on a machine of our own."""
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def execute(argv, cwd, env, shell=False, stdin=None):
    """stdin: a file to read standard input from (`voxface live`'s raw PCM), else none."""
    t = time.monotonic()
    try:
        with open(stdin, "rb") if stdin else open(os.devnull, "rb") as source:
            r = subprocess.run(argv, cwd=cwd, env=env, capture_output=True, timeout=RUN_TIMEOUT_S,
                               shell=shell, executable="/bin/bash" if shell else None, stdin=source)
        rc = r.returncode
        out, err = r.stdout.decode(errors="replace"), r.stderr.decode(errors="replace")
    except subprocess.TimeoutExpired as e:
        rc, out, err = 124, e.stdout or "", f"timed out after {RUN_TIMEOUT_S} s"
        out = out.decode() if isinstance(out, bytes) else out
    except OSError as e:  # the binary itself could not be started
        rc, out, err = 127, "", f"cannot run {argv if shell else argv[0]}: {e}"
    return rc, out, err, time.monotonic() - t


def execute_server(argv, cwd, env, banner, seconds=3.0):
    """A command that serves until stopped (`voxface live --serve`): it must still be running
    after `seconds` with `banner` on stderr; then it gets SIGINT and must exit 0."""
    t = time.monotonic()
    p = subprocess.Popen(argv, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        p.wait(timeout=seconds)
        out, err = p.communicate()
        return p.returncode or 1, out, f"exited before serving: {err}", time.monotonic() - t
    except subprocess.TimeoutExpired:
        p.send_signal(signal.SIGINT)
        try:
            out, err = p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            out, err = p.communicate()
            return 124, out, "did not stop on SIGINT", time.monotonic() - t
    if banner not in err:
        return 1, out, f"no '{banner}' on stderr: {err}", time.monotonic() - t
    return p.returncode, out, err, time.monotonic() - t


def _tail(text, n=3):
    lines = [line for line in text.strip().splitlines() if line.strip()]
    return " | ".join(lines[-n:])


def judge_success(rc, out, err, outputs, cwd, expected_in_dirs):
    problems = []
    if rc != 0:
        problems.append(f"exit {rc}: {_tail(err or out)}")
        return problems
    for name, is_dir in outputs:
        p = pathlib.Path(cwd) / name
        if is_dir and not p.is_dir():
            problems.append(f"{name}: the output folder was not written")
        elif not is_dir and not (p.is_file() and p.stat().st_size > 0):
            problems.append(f"{name}: the output was not written")
    for rel in expected_in_dirs:
        if not (pathlib.Path(cwd) / rel).is_file():
            problems.append(f"{rel}: documented as written, missing")
    if re.search(r"\b(nan|-?inf)\b", out + err, re.I):
        problems.append("NaN or Inf printed")
    return problems


def judge_error(rc, err, expect, outputs, cwd):
    status, text = expect
    problems = []
    lines = [line for line in err.splitlines() if line.strip()]
    if rc != status:
        problems.append(f"exit {rc}, documented {status}: {_tail(err)}")
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr, not one: {_tail(err)}")
    if text and text not in err:
        problems.append(f"stderr lacks the documented '{text}': {_tail(err)}")
    for name, _ in outputs:
        if (pathlib.Path(cwd) / name).exists():
            problems.append(f"{name}: left behind by a failed run")
    return problems


def completeness(help_, words):
    """What the command requires that `words` lack (empty: it is a full invocation). Every
    positional counts: lipsync's input is optional to CLI11 only so that `--version` runs alone."""
    if {"--help", "-h", "--version"} & set(words) or help_.path == ["help"]:
        return []  # these need no input: `voxface help` alone prints the top level's help
    roles = classify(help_, words)
    given = sum(1 for _, role, _ in roles if role == "positional")
    need = [name for name, _, _ in help_.positionals]
    flags = {w.split("=")[0] for w, role, _ in roles if role == "flag"}
    if "--batch" in flags:
        need = []  # a batch's inputs are its list's; its -o folder it cannot do without
        if not flags & {"-o", "--output"}:
            return ["-o DIR"]
    missing = [f"the {name} argument" for name in need[given:]] if given < len(need) else []
    flags_given = {w.split("=")[0] for w, role, _ in roles if role == "flag"}
    for f in help_.required_flags():
        if not flags_given & set(f.names):
            missing.append(f.names[-1])
    return missing


