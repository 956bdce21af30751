"""What the built voxface says about itself: each (sub)command's flags, which take a value, which
are required, their defaults and its subcommands, read from its CLI11 `--help`.

The doc-commands test reads the program, not a copy of its flags, so a flag renamed in the code
and not in the docs fails the test, and a flag renamed in both passes it."""
import re
import subprocess

# A CLI11 value descriptor: a type word (TEXT, INT, FLOAT, FLOAT:FLOAT in [...]) or the choices ({a,b}=a).
_TYPE = re.compile(r"^(?:[A-Z][A-Z0-9_]*(?::|=|\s|$)|\{)")


class Flag:
    def __init__(self, names, takes_value, required, multi, default, description=""):
        self.names = names              # every spelling: ["-o", "--output"]
        self.description = description
        self.takes_value = takes_value  # False for switches (--deltas, --soft/--hard)
        self.required = required
        self.multi = multi              # a vector option: several values after one flag
        self.default = default          # the help's "=VALUE", or None


class CommandHelp:
    def __init__(self, path):
        self.path = path                # ["demo", "figure8"]
        self.flags = {}                 # spelling -> Flag
        self.positionals = []           # (name, required, multi) in order
        self.subcommands = []

    def flag(self, spelling):
        # CLI11 also takes --flag=value; the spelling before '=' is the flag.
        return self.flags.get(spelling.split("=", 1)[0])

    def required_flags(self):
        seen = []
        for f in self.flags.values():
            if f.required and f not in seen:
                seen.append(f)
        return seen


def _entries(lines, section):
    """The entries of one help section, each (first line, description): CLI11 puts the
    description after a gap of two spaces, or on the next lines when the names are long."""
    out, inside = [], False
    for line in lines:
        if re.match(r"^\S.*:$", line):
            inside = line[:-1] == section
            continue
        if not inside or not line.strip():
            continue
        if re.match(r"^  \S", line):
            head, _, description = line[2:].partition("  ")
            out.append([head.strip(), description.strip()])
        elif out:
            out[-1][1] = (out[-1][1] + " " + line.strip()).strip()
    return out


def _parse_flag(head, description):
    # "-o,--output TEXT REQUIRED" / "--soft,--hard{false}" / "--yaw FLOAT:FLOAT in [-60 - 60]=0".
    name_part, _, descriptor = head.partition(" ")
    names = [re.sub(r"\{.*\}$", "", n) for n in name_part.split(",") if n]
    takes_value = bool(_TYPE.match(descriptor))
    default = None
    if takes_value:
        m = re.search(r"=(\S+)", descriptor)
        default = m.group(1) if m else None
    return Flag(names, takes_value, " REQUIRED" in " " + descriptor, " ..." in " " + descriptor, default, description)


def read_help(voxface, path):
    """The help of `voxface PATH... --help` (path [] is the top level)."""
    run = subprocess.run([voxface, *path, "--help"], capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        raise RuntimeError(f"voxface {' '.join(path)} --help: exit {run.returncode}: {run.stderr.strip()}")
    lines = run.stdout.splitlines()
    h = CommandHelp(path)
    for head, description in _entries(lines, "Options"):
        f = _parse_flag(head, description)
        for n in f.names:
            h.flags[n] = f
    for head, _ in _entries(lines, "Positionals"):
        name, _, descriptor = head.partition(" ")
        h.positionals.append((name, "REQUIRED" in descriptor, "..." in descriptor))
    h.subcommands = [head.split()[0] for head, _ in _entries(lines, "Subcommands")]
    return h


class Program:
    """Every command's help, read once."""

    def __init__(self, voxface):
        self.voxface = voxface
        self._helps = {}
        self.top = self.help([])

    def help(self, path):
        key = tuple(path)
        if key == ("help",):
            # `voxface help [COMMAND]` prints the top or a command's help; CLI11 lists it nowhere.
            h = CommandHelp(["help"])
            h.positionals = [("command", False, False)]
            return h
        if key not in self._helps:
            self._helps[key] = read_help(self.voxface, list(path))
        return self._helps[key]

    def all_helps(self):
        """Every command's help, subcommands' too (read on first use)."""
        out, todo = [], [[]]
        while todo:
            path = todo.pop()
            h = self.help(path)
            out.append(h)
            todo += [path + [s] for s in h.subcommands]
        return out

    def split(self, words):
        """words after `voxface` -> (global flags, command path, the command's own words).
        A path that names no subcommand is returned as far as it is known."""
        i, global_flags = 0, []
        while i < len(words) and words[i].startswith("-") and self.top.flag(words[i]):
            global_flags.append(words[i])
            i += 1
        path, h = [], self.top
        if i < len(words) and words[i] == "help" and "help" not in h.subcommands:
            return global_flags, ["help"], words[i + 1:]
        while i < len(words) and words[i] in h.subcommands:
            path.append(words[i])
            h = self.help(path)
            i += 1
        return global_flags, path, words[i:]
