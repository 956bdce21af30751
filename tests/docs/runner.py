"""Running one documented command: its lines (synopsis.py), each resolved (resolve.py), run and
judged (checks.py), repaired when the program refuses a combination the doc does not mean, once
for every doc that gives the same line. A command line inside prose or a table that lacks what the
command requires (`voxface animate -o x.csv`) is a mention, not an invocation: each flag it names
must be one the command takes."""
import copy
import pathlib
import re

import synopsis
from checks import execute_server, completeness, execute, judge_error, judge_success
from inputs import link
from resolve import OUTPUT_FLAGS, Resolver, classify

def _flag_words(nodes):
    for n in nodes:
        if isinstance(n, synopsis.Rep):
            yield from _flag_words([n.node])
        elif isinstance(n, synopsis.Choice):
            for b in n.branches:
                yield from _flag_words(b)
        elif n.text.startswith("-") and n.text != "-":
            yield n.text


# Flags of other programs the docs quote: Chromium's (docs/player.md's browser check), the
# linker's and this test's own (docs/DEVELOPING.md).
FOREIGN_FLAGS = {"--headless", "--disable-gpu", "--no-sandbox", "--virtual-time-budget", "--screenshot",
                 "--dump-dom", "--log-net-log", "--run-all-compositor-stages-before-draw", "--no-undefined",
                 "--only"}


class CommandRunner:
    def __init__(self, program, inputs, work, env, log, shared_view=None):
        self.program, self.inputs, self.work, self.env, self.log = program, inputs, pathlib.Path(work), env, log
        self.resolver = Resolver(inputs) if inputs is not None else None
        self.shared_view = shared_view  # stands in for ../shared in shell lines
        self.done = {}        # _key(line) -> (where, passed): a line documented twice runs once
        self.done_shell = {}  # (assignments, line) -> (where, passed, block)
        self.block_dirs = {}  # a code block -> the folder its lines run in
        self.n = 0
        self.flags_checked = 0  # flags quoted alone in prose, found in some command's --help

    def _folder(self, c):
        if c.block:
            d = self.work / "blocks" / re.sub(r"[^\w.-]", "_", c.block)
        else:
            self.n += 1
            d = self.work / "runs" / f"{self.n:03d}"
        d.mkdir(parents=True, exist_ok=True)
        return d

    def mention(self, c, nodes, help_, path, outcome):
        unknown = [w for w in _flag_words(nodes) if help_.flag(w) is None and self.program.top.flag(w) is None]
        if unknown:
            outcome.failures.append(f"{c.where_text()}: `{c.text}`: {', '.join(unknown)} not a flag of voxface {' '.join(path)}")
            self.log(f"FAIL {c.where_text()}: `{c.text}`: unknown {', '.join(unknown)}")
        else:
            self.log(f"ok   {c.where_text()}: `{c.text}` (a mention: its flags exist)")

    def _live_stdin(self, path, argv):
        """`voxface live` reading stdin (no --input, or --input -): the speech as the raw PCM its
        --format, --rate and --channels describe."""
        if path != ["live"]:
            return None
        value = lambda flag, default: argv[argv.index(flag) + 1] if flag in argv[:-1] else default
        if value("--input", "-") != "-":
            return None
        return self.resolver.inputs.raw("speech", value("--format", "s16le"), int(value("--rate", "16000")),
                                        int(value("--channels", "1")))

    def variant(self, c, words, binary, help_, path, cwd, outcome):
        """Runs one rendered line: (exit status or None when it could not be filled in, problems,
        the argv with its time, for the log)."""
        globals_, path_, own = self.program.split(words if binary != "rhubarb" else ["lipsync"] + words)
        prefix = [str(self.work / "bin" / binary)] + (globals_ + path_ if binary != "rhubarb" else [])
        r = self.resolver.resolve(help_, path, prefix, own)
        for name, target in r.links.items():
            link(target, name, cwd)
        for name, _ in r.outputs:
            p = pathlib.Path(cwd) / name
            if p.is_file() or p.is_symlink():
                p.unlink()
        if r.problems:
            return None, r.problems, r.argv
        if path == ["live"] and "--serve" in own:
            rc, out, err, secs = execute_server(r.argv, cwd, self.env, "live: serving http://127.0.0.1:")
            outcome.runs += 1
            outcome.seconds += secs
            return rc, ([] if rc == 0 else [f"exit {rc}: {err.strip()[-300:]}"]), r.argv + [f"({secs:.1f} s)"]
        rc, out, err, secs = execute(r.argv, cwd, self.env, stdin=self._live_stdin(path, r.argv))
        outcome.runs += 1
        outcome.seconds += secs
        if c.expect_error:
            return rc, judge_error(rc, err, c.expect_error, r.outputs, cwd), r.argv + [f"({secs:.1f} s)"]
        in_dirs = [f"{name}/{rel}" for token, name in r.dirs.items()
                   for rel in re.findall(rf"`{re.escape(token)}/([^`\s]+)`", c.context)]
        return rc, judge_success(rc, out, err, r.outputs, cwd, in_dirs), r.argv + [f"({secs:.1f} s)"]

    def _show(self, argv):
        return " ".join(str(a) for a in argv).replace(f"{self.work}/bin/", "").replace(str(self.work), "$WORK")

    def bare_flag(self, c, outcome):
        """A flag quoted alone must be one of some command's (or another program's, listed)."""
        if c.text in FOREIGN_FLAGS or any(h.flag(c.text) for h in self.program.all_helps()):
            self.flags_checked += 1
            return
        outcome.failures.append(f"{c.where_text()}: `{c.text}`: no voxface command has this flag")
        self.log(f"FAIL {c.where_text()}: `{c.text}`: no voxface command has this flag")

    def run(self, c, outcome):
        if c.where == "flag":
            return self.bare_flag(c, outcome)
        if c.skip_reason:
            self.log(f"skip {c.where_text()}: `{c.text}` ({c.skip_reason})")
            return
        if c.shell:
            return self.run_shell(c, outcome)
        words = synopsis.tokenize(c.text)
        if "COMMAND" in words:
            # `voxface COMMAND --help`, `voxface help [COMMAND]`: every command the program has.
            for name in self.program.top.subcommands:
                one = copy.copy(c)
                one.text = re.sub(r"\bCOMMAND\b", name, c.text)
                self.run(one, outcome)
            return
        binary = "rhubarb" if words[0] == "rhubarb" else "voxface"
        try:
            nodes = synopsis.parse(c.text.split(" ", 1)[1] if " " in c.text else "")
        except ValueError as e:
            outcome.failures.append(f"{c.where_text()}: `{c.text}`: {e}")
            self.log(f"FAIL {c.where_text()}: `{c.text}`: {e}")
            return
        base = synopsis.variants(nodes)[0].words()  # the command path, before any choice is made
        _, path, own = self.program.split(["lipsync"] + base if binary == "rhubarb" else base)
        if own and not path and not own[0].startswith("-"):
            outcome.failures.append(f"{c.where_text()}: `{c.text}`: voxface has no command '{own[0]}'")
            self.log(f"FAIL {c.where_text()}: `{c.text}`: no command '{own[0]}'")
            return
        help_ = self.program.help(path)
        missing = completeness(help_, own) if path else ["a command"]
        if help_.subcommands and not {"--help", "-h"} & set(own):
            missing.append("a subcommand")
        if missing and c.where != "block" and not c.expect_error:
            return self.mention(c, nodes, help_, path, outcome)
        if missing and not c.expect_error:
            outcome.failures.append(f"{c.where_text()}: `{c.text}`: a code block's command line lacking {', '.join(missing)}")
            self.log(f"FAIL {c.where_text()}: `{c.text}`: lacks {', '.join(missing)}")
            return
        out = help_.flag("-o")
        suffixes = list(dict.fromkeys(re.findall(r"\bOUT((?:\.[A-Za-z0-9]+)+)", out.description))) if out else []
        if suffixes:
            synopsis.specialise(nodes, set(out.names), "OUT", suffixes)
        if out and (out.multi or "Repeatable" in out.description):
            synopsis.join_outputs(nodes, set(out.names))
        base, combined, singles = synopsis.variants(nodes)
        done = set()  # the (choice, branch) pairs a passing line has given
        for v in [base, combined] + singles:
            if v is None or (v.covers is not None and v.covers in done):
                continue
            passed, config = self._run_variant(c, v, binary, help_, path, outcome, quiet=v is combined)
            if passed and config is not None:
                done |= synopsis.covered(nodes, config)

    def _key(self, binary, help_, path, words):
        """Lines that differ only in the order of their flags or in their outputs' names (not
        their formats or folders) run the same code: one of them is enough."""
        roles = classify(help_, words)
        positionals = tuple(w for w, role, _ in roles if role == "positional")
        pairs = []
        for w, role, f in roles:
            if role in ("flag", "unknown"):
                pairs.append([w])
            elif role == "value" and pairs:
                folder, _, name = w.rpartition("/")
                pairs[-1].append(f"{folder}/*.{name.partition('.')[2]}" if f in OUTPUT_FLAGS else w)
        return (binary, tuple(path), positionals, tuple(sorted(tuple(p) for p in pairs)))

    def _run_variant(self, c, v, binary, help_, path, outcome, quiet=False):
        """Runs a variant (repaired if refused): (passed, the config that ran). A failure of the
        combined line (`quiet`) is only logged: its options then run one by one."""
        def multi(flag):
            f = help_.flag(flag)
            return f is not None and f.multi

        words = v.words(multi)
        _, _, own = self.program.split(["lipsync"] + words if binary == "rhubarb" else words)
        key = self._key(binary, help_, path, own) + (c.expect_error,)
        if key in self.done:
            where, passed = self.done[key]
            if not quiet:
                self.log(f"{'ok  ' if passed else 'FAIL'} {c.where_text()}: {binary} {' '.join(words)} (as at {where})")
            if not passed and not quiet:
                outcome.failures.append(f"{c.where_text()}: {binary} {' '.join(words)}: as at {where}")
            return passed, None  # what it covered was another doc line's choices
        label = "" if v.focus == "base" else f" [{v.focus}]"
        cwd = self._folder(c)
        rc, problems, argv = self.variant(c, words, binary, help_, path, cwd, outcome)
        config = v.config
        if rc == 2 and problems and not c.expect_error:
            # Perhaps a combination the synopsis does not mean (a flag the chosen output ignores).
            search, message = v.repairs(multi), problems[0]
            while (other := search.next(message)) is not None:
                rc2, p2, argv2 = self.variant(c, other[0], binary, help_, path, cwd, outcome)
                if not p2:
                    label += f" (refused as {' '.join(words)}: {problems[0]})"
                    rc, problems, argv, config = rc2, p2, argv2, other[1]
                    break
                if rc2 != 2:
                    problems, argv = p2, argv2
                    break
                message = p2[0]
        self.done[key] = (c.where_text(), not problems)
        if problems and quiet:
            self.done.pop(key)
            self.log(f"--   {c.where_text()}{label}: {self._show(argv)}: {problems[0]}; each option alone instead")
        elif problems:
            outcome.failures.append(f"{c.where_text()}{label}: {self._show(argv)}: {'; '.join(problems)}")
            self.log(f"FAIL {c.where_text()}{label}: {self._show(argv)}")
            for p in problems:
                self.log(f"       {p}")
        else:
            self.log(f"ok   {c.where_text()}{label}: {self._show(argv)}")
        return not problems, config

    def run_shell(self, c, outcome):
        def local(text):
            text = re.sub(r"(^|\s)(\$\(BUILD\)|build)/bin/voxface(?=\s)", r"\1voxface", text)
            return text.replace("../shared/", f"{self.shared_view}/") if self.shared_view else text

        key = (tuple(c.preamble), local(c.text))
        block_dir = self.block_dirs.get(c.block)
        if key in self.done_shell:
            where, passed, first_block = self.done_shell[key]
            self.block_dirs[c.block] = self.block_dirs[first_block]  # its later lines see those outputs
            self.log(f"{'ok  ' if passed else 'FAIL'} {c.where_text()}: {c.text} (as at {where})")
            if not passed:
                outcome.failures.append(f"{c.where_text()}: {c.text}: as at {where}")
            return
        cwd = block_dir or self._folder(c)
        self.block_dirs[c.block] = cwd
        script = "set -o pipefail\n" + "\n".join(local(p) for p in c.preamble) + "\n" + local(c.text)
        outputs = [(m.group(2), m.group(1) == "--out")
                   for m in re.finditer(r"(?:^|\s)(-o|--output|--report|--overlay|--out)\s+([^\s$`]+)", c.text)]
        rc, out, err, secs = execute(script, cwd, self.env, shell=True)
        outcome.runs += 1
        outcome.seconds += secs
        problems = (judge_error(rc, err, c.expect_error, outputs, cwd) if c.expect_error
                    else judge_success(rc, out, err, outputs, cwd, []))
        self.done_shell[key] = (c.where_text(), not problems, c.block)
        status = "FAIL" if problems else "ok  "
        self.log(f"{status} {c.where_text()}: {local(c.text)} (bash, {secs:.1f} s)")
        for p in problems:
            self.log(f"       {p}")
        if problems:
            outcome.failures.append(f"{c.where_text()}: {c.text}: {'; '.join(problems)}")
