"""Documented command lines as a grammar, and the concrete lines that cover it.

A doc line is either an example (`voxface animate speech.wav -o a.json`) or a synopsis in the
usual notation: `[...]` optional, `a|b` (or `[a | b]`) one of, `X...` or `X ...` one or more,
`--flag ...` a value the doc leaves out. An example is a synopsis without choices. Covering it
means every branch of every choice appears in at least one line that runs: the base line takes
every optional part out and the first branch of every choice, and each variant changes one choice
(and switches on the optional parts around it). The combined line switches every optional part on
at once; what it covers needs no line of its own. A variant the program refuses as a usage error may
be a combination the doc never meant (`--view 3d` with a `.json` output, which ignores it):
`repairs` gives the same variant with other, untouched choices changed, nearest first."""
import itertools
import re
import shlex

ELIDED = "<elided>"  # `--set ...`: the doc leaves the value out; the test uses the flag's default


class Lit:
    def __init__(self, text):
        self.text = text


ALL = -1  # a `together` choice's branch in the combined line: every branch at once


class Choice:
    """One of `branches` (each a list of nodes); an optional part is a choice with an empty last
    branch, taken by the base line. `together` is the flag of a repeatable output whose names the
    combined line gives all at once (`-o OUT.json -o OUT.csv ...`)."""

    def __init__(self, branches, optional):
        self.branches = branches
        self.optional = optional
        self.together = None

    def base(self):
        return len(self.branches) - 1 if self.optional else 0


class Rep:
    """One or more: rendered twice, so a repeatable argument is given more than once. After a
    flag (`--tracks FILE ...`, `-o OUT ...`) the second value follows the first when the flag
    takes several values, else the flag is given again (`-o A -o B`)."""

    def __init__(self, node, after_flag=None):
        self.node = node
        self.after_flag = after_flag


def tokenize(text):
    text = text.replace("\\|", "|")
    text = re.sub(r"(?<!\$)\[", " [ ", text)
    text = text.replace("]", " ] ")
    try:
        return shlex.split(text)
    except ValueError:
        return text.split()


def _word(t):
    rep = len(t) > 3 and t.endswith("...")
    if rep:
        t = t[:-3]
    node = Lit(t)
    if "|" in t.strip("|"):
        node = Choice([[Lit(a)] for a in t.split("|")], optional=False)
    return Rep(node) if rep else node


def _branches(tokens, i, closing):
    branches, items = [], []
    while i < len(tokens):
        t = tokens[i]
        if t == "]":
            if not closing:
                raise ValueError("an unmatched ']'")
            break
        if t == "[":
            inner, i = _branches(tokens, i + 1, closing=True)
            items.append(Choice(inner + [[]], optional=True))
        elif t == "|":
            branches.append(items)
            items = []
        elif t == "...":
            if not items:
                raise ValueError("'...' with nothing before it")
            prev = items[-1]
            # After a flag it stands for the flag's value; after anything else, "more of these".
            if isinstance(prev, Lit) and prev.text.startswith("-"):
                items.append(Lit(ELIDED))
            else:
                flag = items[-2].text if len(items) > 1 and isinstance(items[-2], Lit) and items[-2].text.startswith("-") else None
                items[-1] = Rep(prev, after_flag=flag)
        else:
            items.append(_word(t))
        i += 1
    else:
        if closing:
            raise ValueError("an unclosed '['")
    return branches + [items], i


def parse(text):
    """The synopsis text after `voxface` as a node list; ValueError on unbalanced brackets."""
    branches, _ = _branches(tokenize(text), 0, closing=False)
    return branches[0] if len(branches) == 1 else [Choice(branches, optional=False)]


def _choices(nodes, ancestors=(), out=None):
    """Every Choice with the (choice, branch) pairs that must be taken to reach it."""
    out = [] if out is None else out
    for n in nodes:
        if isinstance(n, Rep):
            n = n.node
        if isinstance(n, Choice):
            out.append((n, ancestors))
            for b, branch in enumerate(n.branches):
                _choices(branch, ancestors + ((n, b),), out)
    return out


def _taken(n, config):
    b = config.get(id(n), n.base())
    return list(range(len(n.branches))) if b == ALL else [b]


def render(nodes, config, multi=lambda flag: True):
    """multi(flag): whether the flag takes several values after it (the program's --help)."""
    words = []
    for n in nodes:
        if isinstance(n, Rep):
            one = render([n.node], config, multi)
            if isinstance(n.node, Choice) and config.get(id(n.node)) == ALL:
                words += one  # every name once already
                continue
            again = [n.after_flag] if n.after_flag and not multi(n.after_flag) else []
            words += one + again + one
        elif isinstance(n, Choice):
            for i, b in enumerate(_taken(n, config)):
                words += ([n.together] if i else []) + render(n.branches[b], config, multi)
        else:
            words.append(n.text)
    return words


def covered(nodes, config):
    """The (choice, branch) pairs a line with this config gives."""
    out = set()
    for n in nodes:
        n = n.node if isinstance(n, Rep) else n
        if isinstance(n, Choice):
            for b in _taken(n, config):
                out.add((id(n), b))
                out |= covered(n.branches[b], config)
    return out


class Variant:
    def __init__(self, nodes, config, pinned, focus, covers=None):
        self.nodes = nodes
        self.config = config  # id(choice) -> branch
        self.pinned = pinned  # ids of the choices this variant is about
        self.focus = focus    # what it covers, for the log
        self.covers = covers  # the (choice, branch) it is there for; None: the base and combined lines

    def words(self, multi=lambda flag: True):
        return render(self.nodes, self.config, multi)

    def repairs(self, multi=lambda flag: True):
        return RepairSearch(self, multi, fallback=self.covers is not None)


class RepairSearch:
    """Other lines for a variant the program refused as a usage error, one at a time: first the
    changes the refusals point at (a branch whose words the message names, as `--view 3d` or
    `OUT.mp4` in "--yaw ... needs --view 3d" or "no -o OUT.mp4 is given"), up to three in a row;
    then (`fallback`) the cheapest other changes, a choice's other branch before an optional part
    switched on, at most two at once. `next(message)` gives the next (words, config), or None."""

    LIMIT = 24

    def __init__(self, variant, multi, fallback):
        self.v, self.multi = variant, multi
        self.free = [c for c, _ in _choices(variant.nodes) if id(c) not in variant.pinned]
        self.seen = {tuple(variant.words(multi))}
        self.chain, self.changed = dict(variant.config), set()
        self.tries = 0
        self.fallback = self._cheapest() if fallback else iter(())

    def _words(self, config):
        return render(self.v.nodes, config, self.multi)

    def _hinted(self, message):
        tokens = set(re.findall(r"[\w.+-]+", message))
        for c in self.free:
            if id(c) in self.changed or self.chain.get(id(c)) == ALL:
                continue
            for b in range(len(c.branches)):
                if b == self.chain.get(id(c), c.base()):
                    continue
                named = [w for w in render(c.branches[b], self.chain, self.multi) if w in tokens and len(w) > 1]
                config = dict(self.chain)
                config[id(c)] = b
                if named and tuple(self._words(config)) not in self.seen:
                    self.changed.add(id(c))
                    self.chain = config
                    return config
        return None

    def _cheapest(self):
        combos = [(combo, sum(2 if c.optional else 1 for c in combo))
                  for k in (1, 2) for combo in itertools.combinations(self.free, k)]
        for combo, _ in sorted(combos, key=lambda x: x[1]):
            alternatives = [[b for b in range(len(c.branches)) if b != self.v.config.get(id(c), c.base())] for c in combo]
            for picks in itertools.product(*alternatives):
                config = dict(self.v.config)
                config.update({id(c): b for c, b in zip(combo, picks)})
                yield config

    def next(self, message):
        if self.tries >= self.LIMIT:
            return None
        config = self._hinted(message) if len(self.changed) < 3 else None
        while config is None:
            config = next(self.fallback, None)
            if config is None:
                return None
            if tuple(self._words(config)) in self.seen:
                config = None  # the change was inside a part this line leaves out
        words = self._words(config)
        self.seen.add(tuple(words))
        self.tries += 1
        return words, config


def variants(nodes):
    """(the base line, the combined line or None, one variant per branch neither takes)."""
    base = {id(c): c.base() for c, _ in _choices(nodes)}
    everything = {id(c): (ALL if c.together else 0 if c.optional else c.base()) for c, _ in _choices(nodes)}
    combined = Variant(nodes, everything, set(), "every option at once")
    if combined.words() == render(nodes, base):
        combined = None
    singles = []
    for c, ancestors in _choices(nodes):
        for b in range(len(c.branches)):
            if b == c.base():
                continue
            config = dict(base)
            config.update({id(a): ab for a, ab in ancestors})
            config[id(c)] = b
            shown = " ".join(render(c.branches[b], config)) or "(left out)"
            singles.append(Variant(nodes, config, {id(c)} | {id(a) for a, _ in ancestors}, shown, (id(c), b)))
    return Variant(nodes, base, set(), "base"), combined, singles


def specialise(nodes, flags, name, suffixes):
    """`-o OUT` where the program's help lists OUT.json, OUT.mp4, ...: a bare OUT stands for any
    of them, so it becomes their choice (the first, as the help lists them, in the base line)."""
    def choice():
        return Choice([[Lit(name + s)] for s in suffixes], optional=False)

    for i, n in enumerate(nodes):
        if isinstance(n, Choice):
            for b in n.branches:
                specialise(b, flags, name, suffixes)
        elif isinstance(n, Rep) and isinstance(n.node, Lit) and n.node.text == name and n.after_flag in flags:
            nodes[i] = Rep(choice(), n.after_flag)
        elif isinstance(n, Lit) and n.text == name and i > 0 and isinstance(nodes[i - 1], Lit) and nodes[i - 1].text in flags:
            nodes[i] = choice()
    return nodes


def join_outputs(nodes, repeatable):
    """Marks each choice of names after a repeatable output flag as `together`."""
    for i, n in enumerate(nodes):
        n = n.node if isinstance(n, Rep) else n
        if isinstance(n, Choice):
            prev = nodes[i - 1] if i > 0 else None
            if isinstance(prev, Lit) and prev.text in repeatable and all(len(b) == 1 and isinstance(b[0], Lit) for b in n.branches):
                n.together = prev.text
            for b in n.branches:
                join_outputs(b, repeatable)
    return nodes
