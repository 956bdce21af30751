#!/usr/bin/env python3
"""Runs every voxface command line README.md and docs/*.md document (CTest DocCommands and
DocCommandsShared; docs/DEVELOPING.md "Tests"), so a renamed flag, a removed option, a wrong value
or a wrong output name in a doc fails `make test`, as the API examples of docs/api.md are built
and run (cmake/VoxDocExamples.cmake).

  doc_commands.py --voxface build/bin/voxface --source . --work build/doc_commands [--part shared]

`--part local` (the default) runs everything that needs no ../shared, on inputs made here
(inputs.py); `--part shared` runs the lines that name ../shared (the 80/20 GRID split) on the
first five GRID s1 clips, and exits 77 (CTest's skip) when ../shared is absent. Every command is
printed with its result; the exit status is 1 when any failed.

A synopsis is run as lines covering each of its choices (synopsis.py); a mention in prose or a
table (`voxface animate -o x.csv`) has its flags checked against the command's --help. An
intentional error example is marked `# error (exit N): TEXT` in its code block (docs_extract.py)."""
import argparse
import os
import pathlib
import re
import shutil
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in the source tree from a test run
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from checks import Outcome, cpu_seconds  # noqa: E402
from cli_help import Program  # noqa: E402
from docs_extract import extract  # noqa: E402
from inputs import Inputs, SetupError, grid_subset  # noqa: E402
from runner import CommandRunner  # noqa: E402


def needs_shared(c):
    return "../shared" in c.text or any("../shared" in p for p in c.preamble)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--voxface", required=True, help="the built voxface binary")
    ap.add_argument("--source", required=True, help="the repository root (README.md, docs/, models/)")
    ap.add_argument("--work", required=True, help="a scratch folder, emptied first")
    ap.add_argument("--part", choices=("local", "shared"), default="local")
    ap.add_argument("--shared", help="the shared data folder (default: SOURCE/../shared)")
    ap.add_argument("--only", help="run only the commands whose FILE:LINE or text matches this regex")
    args = ap.parse_args()

    started = time.monotonic()
    voxface = str(pathlib.Path(args.voxface).resolve())
    work = pathlib.Path(args.work).resolve()
    shared = pathlib.Path(args.shared or pathlib.Path(args.source) / ".." / "shared").resolve()
    if args.part == "shared" and not (shared / "data" / "grid-s1" / "video").is_dir():
        print(f"doc-commands: skipped: ../shared not present ({shared}/data/grid-s1/video)")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    (work / "bin").mkdir(parents=True)
    for name in ("voxface", "rhubarb"):  # `rhubarb` is the documented link to voxface
        (work / "bin" / name).symlink_to(voxface)
    env = dict(os.environ, PATH=f"{work / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")

    def log(line):
        print(line, flush=True)

    program = Program(voxface)
    commands = [c for c in extract(args.source, set(program.top.subcommands))
                if needs_shared(c) == (args.part == "shared")]
    if args.only:
        commands = [c for c in commands if re.search(args.only, c.where_text()) or re.search(args.only, c.text)]
    if not commands:
        print(f"doc-commands: no documented command for --part {args.part}" + (f" matching {args.only}" if args.only else ""))
        return 1
    lines = sum(1 for c in commands if c.where != "flag")
    log(f"doc-commands: {lines} documented command lines and {len(commands) - lines} flags quoted alone "
        f"({args.part}), voxface {voxface}")

    outcome, runner = Outcome(), None
    try:
        inputs = Inputs(str(work / "bin" / "voxface"), args.source, work, log)
        view = grid_subset(shared, work) if args.part == "shared" else None
        runner = CommandRunner(program, inputs, work, env, log, shared_view=view)
        for c in commands:
            runner.run(c, outcome)
    except SetupError as e:
        outcome.failures.append(f"setup: {e}")
        log(f"FAIL setup: {e}")

    if runner is not None and runner.flags_checked:
        log(f"doc-commands: {runner.flags_checked} flags quoted alone are flags of some command")
    log(f"doc-commands: {lines} command lines, {outcome.runs} runs ({outcome.seconds:.0f} s), "
        f"{len(outcome.failures)} failed, {time.monotonic() - started:.0f} s in all, {cpu_seconds():.0f} s of CPU")
    for f in outcome.failures:
        log(f"  failed: {f}")
    return 1 if outcome.failures else 0


if __name__ == "__main__":
    sys.exit(main())
