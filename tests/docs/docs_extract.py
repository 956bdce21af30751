"""Every documented voxface command line of README.md and docs/*.md, with where it is.

- Code blocks (no language, sh, bash, shell, console): every line that runs `voxface`,
  `build/bin/voxface` or `rhubarb` (the link), continuation lines joined. A line with shell
  expansions (`$V`, `$(ls ...)`) runs through bash after the block's assignments (`V=...`);
  other lines are skipped and listed as not voxface's.
- Inline code in tables and prose that starts with `voxface ` (or `rhubarb `), inline code
  that starts with a subcommand and a flag (`animate --no-phonetic`), which names that flag, and
  inline code that starts with a flag (`--no-baselines`), which must be some command's.

An intentional error example ends with the comment `# error (exit N): TEXT`: the test checks that
it exits N with TEXT in its one line of stderr and leaves no output."""
import pathlib
import re

BINARIES = ("build/bin/voxface", "$(BUILD)/bin/voxface", "voxface", "rhubarb")
_ERROR_MARK = re.compile(r"^error \(exit (\d+)\):\s*(.*)$")
_FENCE = re.compile(r"^\s*```(\S*)\s*$")


class DocCommand:
    def __init__(self, file, line, where, text, context="", block=None):
        self.file, self.line, self.where = file, line, where
        self.text = text          # "voxface animate ..." (the binary as the doc writes it)
        self.context = context    # the table row or paragraph around it
        self.block = block        # code blocks: an id shared by the block's lines
        self.shell = False        # run through bash (expansions), after `preamble`
        self.preamble = []
        self.expect_error = None  # (exit status, text) for a marked error example
        self.skip_reason = None   # a code-block line that is not a voxface command

    def where_text(self):
        return f"{self.file}:{self.line}"


def _strip_comment(line):
    """(command, comment) with a shell comment split off, quotes respected."""
    quote = None
    for i, ch in enumerate(line):
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip(), line[i + 1:].strip()
    return line.rstrip(), ""


def _command_start(text):
    for b in BINARIES:
        if text == b or text.startswith(b + " "):
            return b
    return None


def _blocks(lines, rel, out):
    """Code blocks' lines; returns the line numbers inside blocks (the inline pass skips them)."""
    inside, lang, start, logical, used = False, "", 0, [], set()
    for n, raw in enumerate(lines, 1):
        m = _FENCE.match(raw)
        if m and not inside:
            inside, lang, start, logical = True, m.group(1), n, []
            used.add(n)
            continue
        if not inside:
            continue
        used.add(n)
        if m:
            inside = False
            if lang in ("", "sh", "bash", "shell", "console"):
                _block_commands(logical, rel, start, out)
            continue
        # Continuations: a trailing backslash, or (outside shell blocks) an indented synopsis line.
        if logical and (logical[-1][1].endswith("\\") or (lang == "" and raw[:1].isspace() and raw.strip())):
            logical[-1][1] = logical[-1][1].rstrip("\\").rstrip() + " " + raw.strip()
        else:
            logical.append([n, raw.strip()])
    return used


def _block_commands(logical, rel, start, out):
    """A block's commands; a block with no voxface command at all (an output sample) adds none."""
    if not any(_command_start(_strip_comment(t.removeprefix("$ "))[0]) for _, t in logical):
        return
    preamble = []
    for n, text in logical:
        if text.startswith("$ "):
            text = text[2:]  # a console prompt
        command, comment = _strip_comment(text)
        if not command:
            continue
        c = DocCommand(rel, n, "block", command, block=f"{rel}:{start}")
        binary = _command_start(command)
        if re.match(r"^[A-Za-z_]\w*=\S*$", command):
            preamble.append(command)
            continue
        if binary is None:
            c.skip_reason = "not a voxface command"
        elif "$" in command or "`" in command:
            c.shell, c.preamble = True, list(preamble)
        mark = _ERROR_MARK.match(comment)
        if mark:
            c.expect_error = (int(mark.group(1)), mark.group(2).strip())
        out.append(c)


def _spans(text):
    for m in re.finditer(r"`([^`]+)`", text):
        yield m.start(), m.group(1)


def _inline(lines, rel, used, subcommands, out):
    def add(n, span, where, context):
        span = " ".join(span.replace("\\|", "|").split())
        binary = _command_start(span)
        if binary == span:
            return  # the program's name alone, not a command line
        if binary is None:
            first = span.split(" ", 1)
            flag = re.match(r"^--[a-zA-Z][\w-]*", span)
            if len(first) == 2 and first[0] in subcommands and first[1].startswith("-"):
                span = "voxface " + span  # `animate --no-phonetic`: a flag of that command
            elif flag:
                # `--no-baselines` alone: a flag of some command (which one, the prose says).
                out.append(DocCommand(rel, n, "flag", flag.group(0), context=context))
                return
            else:
                return
        out.append(DocCommand(rel, n, where, span, context=context))

    paragraph = []  # (line number, text)

    def flush():
        if not paragraph:
            return
        text = "\n".join(t for _, t in paragraph)
        for at, span in _spans(text):
            add(paragraph[0][0] + text.count("\n", 0, at), span, "prose", text.replace("\n", " "))
        paragraph.clear()

    for n, raw in enumerate(lines, 1):
        if n in used or not raw.strip():
            flush()
            continue
        if raw.lstrip().startswith("|"):
            flush()
            for _, span in _spans(raw):
                add(n, span, "table", raw)
            continue
        paragraph.append((n, raw))
    flush()


def extract(source, subcommands):
    """Every command of README.md and docs/*.md under `source`, in file order."""
    root = pathlib.Path(source)
    files = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    out = []
    for f in files:
        lines = f.read_text(encoding="utf-8").splitlines()
        rel = str(f.relative_to(root))
        found = []
        used = _blocks(lines, rel, found)
        _inline(lines, rel, used, subcommands, found)
        out += sorted(found, key=lambda c: c.line)
    return out
