#!/usr/bin/env python3
"""Every fenced code block of a markdown page is tested, or says why not (docs/reliability.md,
"Documentation that is tested", holds the vocabulary this script reads).

    check_docs.py --root SRC --build BUILD PAGE.md...   check the pages; one line per failure,
                                                        PAGE:LINE: what is wrong; exit 1 if any
    check_docs.py --self-test --root SRC --build BUILD  the checker must report each broken block
                                                        of tests/docs/broken.md, and pass good.md

A page is a session: its blocks run in order in one temporary folder, where `build`,
`examples`, `models` and `python` link to the tree and `tvsolve` is first on PATH.
"""

import argparse
import csv
import os
import re
import shlex
import subprocess
import sys
import tempfile
import textwrap
import time

FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([\w+-]*)\s*$")
MARKER = re.compile(r"^\s*<!--\s*(.*?)\s*-->\s*$")
RUNNABLE = {"sh": "sh", "bash": "sh", "shell": "sh", "python": "python", "py": "python",
            "toml": "toml"}
KINDS = ("run", "output", "excerpt", "sketch", "not run", "file")
VALUE = re.compile(r"<!--\s*value:\s*(.*?)\s*-->")
NUMBER = re.compile(r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?")
LINKED = ("build", "examples", "models", "python")


class Block:
    def __init__(self, page, line, lang, body, marker, marker_line, before):
        self.page, self.line, self.lang, self.body = page, line, lang, body
        self.marker, self.marker_line, self.before = marker, marker_line, before
        self.kind, self.options, self.text = None, {}, ""
        self.output = None  # what a run printed (for an output block after it)

    def where(self):
        return f"{self.page}:{self.line}"


def parse_marker(text, root):
    """`<!-- KIND key=value flag ... : free text -->` -> (kind, options, text).
    `<!-- PATH -->` alone, PATH a file of the tree, is kind `file`."""
    if re.fullmatch(r"[\w./-]+", text) and os.path.isfile(os.path.join(root, text)):
        return "file", {}, text
    head, _, rest = text.partition(":")
    # A colon inside a quoted option (mask="a:b") belongs to the head.
    while head.count('"') % 2 == 1 and _:
        more, _, rest = rest.partition(":")
        head = head + ":" + more
    words = shlex.split(head)
    if not words:
        return None, {}, text
    kind, words = words[0], words[1:]
    if kind == "not" and words[:1] == ["run"]:
        kind, words = "not run", words[1:]
    if kind not in KINDS:
        return None, {}, text
    options = {}
    for word in words:
        key, eq, value = word.partition("=")
        options[key] = value if eq else True
    return kind, options, rest.strip()


def read_blocks(page, root):
    """The fenced blocks of `page`, with the marker line above each (if any)."""
    with open(os.path.join(root, page), encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, lang = m.group(1), m.group(2), m.group(3).lower()
        start, body = i, []
        i += 1
        while i < len(lines) and not re.match(r"^\s*" + re.escape(fence) + r"\s*$", lines[i]):
            line = lines[i]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            i += 1
        i += 1
        j = start - 1
        while j >= 0 and not lines[j].strip():
            j -= 1
        mm = MARKER.match(lines[j]) if j >= 0 else None
        before = "\n".join(lines[max(0, j - 6):j + 1])
        blocks.append(Block(page, start + 1, lang, "\n".join(body) + "\n",
                            mm.group(1) if mm else None, j + 1, before))
    return blocks


def normalize(text, block, tmp):
    """The comparison form of an output: trailing spaces and blank lines gone, the session
    folder shown as `.`, and what the marker says varies masked on both sides."""
    text = text.replace(tmp + "/", "").replace(tmp, ".")
    out = []
    for line in text.split("\n"):
        line = line.rstrip()
        for word in str(block.options.get("varies", "")).split(","):
            if word:
                line = re.sub(r"(\b" + re.escape(word) + r"\b[\s=:(]*)" + NUMBER.pattern,
                              r"\1<varies>", line)
        if "mask" in block.options:
            line = re.sub(block.options["mask"], "<varies>", line)
        out.append(line)
    return "\n".join(out).strip("\n")


def check_output(block, previous, tmp, errors):
    if "file" in block.options:
        path = os.path.join(tmp, block.options["file"])
        if not os.path.isfile(path):
            errors.append(f"{block.where()}: output: {block.options['file']} was not written "
                          "by the blocks above")
            return
        with open(path, encoding="utf-8", errors="replace") as f:
            got = f.read()
    elif previous is None or previous.output is None:
        errors.append(f"{block.where()}: output: no run block above it on the page")
        return
    else:
        got = previous.output
    want, got = normalize(block.body, block, tmp), normalize(got, block, tmp)
    if "subset" in block.options:
        missing = [w for w in want.split("\n") if not any(same_line(w, g) for g in got.split("\n"))]
        if missing:
            errors.append(f"{block.where()}: output: printed no line {missing[0]!r}; it "
                          f"printed:\n{textwrap.indent(got, '    ')}")
    elif len(want.split("\n")) != len(got.split("\n")) or not all(
            same_line(w, g) for w, g in zip(want.split("\n"), got.split("\n"))):
        errors.append(f"{block.where()}: output differs from what it prints:\n"
                      + "".join(f"    shown:   {a}\n    printed: {b}\n"
                                for a, b in zip_longest(want.split("\n"), got.split("\n"))
                                if not same_line(a, b))[:3000])


def same_line(shown, printed):
    """A shown line is the printed one; `…` in it stands for any text."""
    if "…" not in shown:
        return shown == printed
    pattern = ".*".join(re.escape(part) for part in shown.split("…"))
    return re.fullmatch(pattern, printed) is not None


def zip_longest(a, b):
    n = max(len(a), len(b))
    return [(a[i] if i < len(a) else "(nothing)", b[i] if i < len(b) else "(nothing)")
            for i in range(n)]


def environment(build, bindir, home):
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([build, bindir, env.get("PATH", "")])
    env["PYTHONPATH"] = os.path.join(build, "python")
    env["MPLBACKEND"] = "Agg"
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["TVSOLVE_CLI"] = os.path.join(build, "tvsolve")
    env["HOME"] = home  # `cmake --install build --prefix "$HOME/.local"` installs into the session
    # Open MPI as root in a container (README.md, "Run distributed"), on shared memory.
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl="self,vader", OMPI_MCA_rmaps_base_oversubscribe="1")
    return env


def run_process(block, argv, tmp, env, errors, stdin=None):
    expected = int(block.options.get("exit", 0))
    timeout = float(block.options.get("timeout", 300))
    start = time.monotonic()
    try:
        p = subprocess.run(argv, cwd=tmp, env=env, input=stdin, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=timeout, text=True,
                           errors="replace")
    except subprocess.TimeoutExpired:
        errors.append(f"{block.where()}: ran past {timeout:g} s (make the shown sizes smaller, "
                      "or give the marker timeout=S)")
        return None
    block.output = p.stdout
    if p.returncode != expected:
        errors.append(f"{block.where()}: exited {p.returncode}, expected {expected}; it "
                      f"printed:\n{textwrap.indent(p.stdout[-3000:], '    ')}")
    if os.environ.get("TVSOLVE_DOCS_VERBOSE"):
        print(f"{block.where()}: {block.lang} ran in {time.monotonic() - start:.1f} s")
    return p


def run_sh(block, tmp, env, errors):
    skip = set()
    for item in str(block.options.get("skip", "")).split(","):  # 1,3 or 6-13: lines of the block
        if item:
            first, _, last = item.partition("-")
            skip.update(range(int(first), int(last or first) + 1))
    lines = block.body.split("\n")
    script = "\n".join(("# (not run here) " + l if i + 1 in skip else l)
                       for i, l in enumerate(lines))
    if "setup" in block.options:  # the marker's own commands, run first (the reader sees them)
        script = block.options["setup"] + "\n" + script
    run_process(block, ["bash", "-e", "-o", "pipefail", "-c", script], tmp, env, errors)


def run_toml(block, tmp, env, errors):
    name = block.options.get("save", f"block-{block.line}.toml")
    with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
        f.write(block.body)
    argv = ["tvsolve", "run", name]
    if "parse" in block.options:  # read and checked, not run: --dump writes it back out
        argv += ["--dump", name + ".dumped"]
    run_process(block, argv, tmp, env, errors)


PYTHON_DRIVER = r'''
import json, re, sys, traceback, io, contextlib
blocks = json.load(open(sys.argv[1]))
scope = {"__name__": "__main__"}
failed = 0
def fail(where, text):
    global failed
    failed += 1
    print(f"{where}: {text}")
def matches(want, got):
    pattern = ".*".join(re.escape(part) for part in re.split(r"…|\.\.\.", want.strip()))
    return re.fullmatch(pattern, got.strip(), re.S) is not None
for b in blocks:
    try:
        exec(compile(b["setup"], b["where"] + " (marker setup)", "exec"), scope)
    except BaseException:
        fail(b["where"], "the marker's setup raised:\n" + traceback.format_exc(limit=-1))
        continue
    lines = b["body"].split("\n")
    if not b["body"].lstrip().startswith(">>>"):
        try:
            exec(compile("\n" * (b["line"]) + b["body"], b["page"], "exec"), scope)
        except BaseException:
            fail(b["where"], "raised:\n" + traceback.format_exc(limit=-3))
        continue
    # An interactive session: each >>> line, and what follows it up to the next, is compared
    # with what it prints, or with the exception it raises as `Type: message` (… stands for any
    # text).
    i = 0
    while i < len(lines):
        if not lines[i].startswith(">>> "):
            i += 1
            continue
        source, i = lines[i][4:], i + 1
        want = []
        while i < len(lines) and not lines[i].startswith(">>> "):
            want.append(lines[i]); i += 1
        want = "\n".join(want)
        out = io.StringIO()
        try:
            with contextlib.redirect_stdout(out):
                value = eval(compile(source, b["where"], "single"), scope)
            got = out.getvalue()
        except Exception as e:
            got = out.getvalue() + f"{type(e).__name__}: {e}"
        if not matches(want, got):
            fail(b["where"], f">>> {source}\n    shown:   {want.strip()}\n    printed: {got.strip()}")
sys.exit(1 if failed else 0)
'''


def run_python(blocks, tmp, env, errors):
    import json
    data = [{"page": b.page, "line": b.line, "where": b.where(), "body": b.body,
             "setup": "\n".join(part.strip() for part in
                                  str(b.options.get("setup", "")).split(";"))} for b in blocks]
    with open(os.path.join(tmp, "python-blocks.json"), "w", encoding="utf-8") as f:
        json.dump(data, f)
    with open(os.path.join(tmp, "python-driver.py"), "w", encoding="utf-8") as f:
        f.write(PYTHON_DRIVER)
    timeout = sum(float(b.options.get("timeout", 300)) for b in blocks)
    try:
        p = subprocess.run([sys.executable, "python-driver.py", "python-blocks.json"],
                           cwd=tmp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=timeout, errors="replace")
    except subprocess.TimeoutExpired:
        errors.append(f"{blocks[0].where()}: the page's Python blocks ran past {timeout:g} s")
        return
    if p.returncode != 0:
        errors.append(p.stdout.rstrip() or f"{blocks[0].where()}: python exited {p.returncode}")
    if os.environ.get("TVSOLVE_DOCS_VERBOSE"):
        print(f"{blocks[0].page}: {len(blocks)} python blocks ran:\n{p.stdout}")


def dedented(lines):
    return textwrap.dedent("\n".join(lines)).rstrip().split("\n")


def check_excerpt(block, root, errors):
    path = os.path.join(root, block.text)
    if not os.path.isfile(path):
        errors.append(f"{block.where()}: excerpt: no file {block.text}")
        return
    with open(path, encoding="utf-8") as f:
        file_lines = [l.rstrip() for l in f.read().split("\n")]
    want = dedented([l.rstrip() for l in block.body.rstrip("\n").split("\n")])
    n = len(want)
    for start in range(len(file_lines) - n + 1):
        if dedented(file_lines[start:start + n]) == want:
            return
    errors.append(f"{block.where()}: excerpt: these {n} lines are not in {block.text} "
                  "(as they stand, in order)")


def check_file(block, root, errors):
    with open(os.path.join(root, block.text), encoding="utf-8") as f:
        if f.read() != block.body:
            errors.append(f"{block.where()}: differs from {block.text} (the block must be the "
                          "file's whole text)")


def check_values(page, root, errors):
    """`NUMBER<!-- value: PATH KEY=VALUE... col=COLUMN -->` or `... re=REGEX`: the number
    quoted just before the marker equals the file's, to the digits quoted."""
    with open(os.path.join(root, page), encoding="utf-8") as f:
        lines = f.read().split("\n")
    for n, line in enumerate(lines, 1):
        line = re.sub(r"`[^`]*`", "", line)  # a marker shown as code is an example, not a claim
        for m in VALUE.finditer(line):
            where = f"{page}:{n}"
            quoted = NUMBER.findall(plain_number(strip_markers(line[:m.start()])))
            if not quoted:
                errors.append(f"{where}: value: no number before the marker")
                continue
            words = shlex.split(m.group(1))
            path, options = words[0], dict(w.partition("=")[::2] for w in words[1:])
            try:
                actual = lookup(os.path.join(root, path), options)
            except (OSError, ValueError, KeyError, IndexError) as e:
                errors.append(f"{where}: value: {path}: {e}")
                continue
            if not same_to_digits(quoted[-1], actual, options.get("scale")):
                errors.append(f"{where}: the prose says {quoted[-1]}, {path} says {actual}")


SUPERSCRIPT = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


def plain_number(text):
    """The prose's 3.750·10⁻³ and 2·10⁴ as 3.750e-3 and 2e4; a typographic minus as '-'."""
    text = re.sub(r"\s?[·×]\s?10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)",
                  lambda m: "e" + m.group(1).translate(SUPERSCRIPT), text)
    return text.replace("−", "-").replace("**", "")


def strip_markers(text):
    return re.sub(r"<!--.*?-->", "", text)


def lookup(path, options):
    with open(path, encoding="utf-8") as f:
        if "re" in options:
            m = re.search(options["re"], f.read(), re.M)
            if not m:
                raise ValueError(f"no match for re={options['re']}")
            return m.group(1)
        rows = list(csv.DictReader(f))
    where = {k: v for k, v in options.items() if k not in ("col", "scale")}
    chosen = [r for r in rows if all(r.get(k) == v for k, v in where.items())]
    if len(chosen) != 1:
        raise ValueError(f"{len(chosen)} rows have {where} (need exactly one)")
    return chosen[0][options["col"]]


def same_to_digits(quoted, actual, scale=None):
    """Whether `actual` (times scale) rounds to `quoted` at the precision quoted."""
    value = float(actual) * float(scale or 1)
    q = float(quoted)
    mantissa = quoted.lower().split("e")[0].lstrip("+-")
    decimals = len(mantissa.split(".")[1]) if "." in mantissa else 0
    exponent = int(quoted.lower().split("e")[1]) if "e" in quoted.lower() else 0
    half_ulp = 0.5 * 10.0 ** (exponent - decimals)
    return abs(value - q) <= half_ulp * (1 + 1e-9)


MEASURED = re.compile(r"\d ?(ns|µs|ms|s)\b|\d ?×|\d times\b|\d\.\d+e[-+]?\d+|\d ?%|\d+ tests\b")


def list_numbers(page, root):
    """Prose lines (outside code blocks) that look like they quote a measurement and carry no
    value marker: the candidates for a marker, or for rewording."""
    with open(os.path.join(root, page), encoding="utf-8") as f:
        inside = False
        for n, line in enumerate(f, 1):
            if FENCE.match(line.rstrip("\n")):
                inside = not inside
                continue
            text = re.sub(r"`[^`]*`", "", strip_markers(line))
            if not inside and MEASURED.search(text) and "value:" not in line:
                print(f"{page}:{n}: {line.strip()[:150]}")


def check_page(page, root, build):
    errors = []
    blocks = read_blocks(page, root)
    check_values(page, root, errors)
    for b in blocks:
        if b.marker is None:
            if b.lang in RUNNABLE:
                b.kind = "run"
            else:
                errors.append(
                    f"{b.where()}: a ```{b.lang} block with no marker: put one of "
                    "<!-- PATH -->, <!-- excerpt: PATH -->, <!-- run -->, <!-- output -->, "
                    "<!-- not run: WHERE IT IS EXERCISED -->, <!-- sketch: WHY --> on the line "
                    "above it (docs/reliability.md, \"Documentation that is tested\")")
            continue
        b.kind, b.options, b.text = parse_marker(b.marker, root)
        if b.kind is None:
            errors.append(f"{page}:{b.marker_line}: unknown marker <!-- {b.marker} --> above "
                          f"the block at line {b.line} (a PATH that does not exist?)")
        elif b.kind in ("sketch", "not run") and not b.text:
            errors.append(f"{b.where()}: <!-- {b.kind}: ... --> must say why (or where it runs)")
        elif b.kind == "sketch" and "sketch" not in (strip_markers(b.before) + b.body).lower():
            errors.append(f"{b.where()}: a sketch must say so where the reader sees it (the word "
                          "'sketch' in the prose just above or in the block)")
        elif b.kind == "run" and b.lang not in RUNNABLE:
            errors.append(f"{b.where()}: <!-- run --> on a ```{b.lang} block: only sh, python "
                          "and toml blocks run")
        elif b.kind == "run" and "skip" in b.options and not b.text:
            errors.append(f"{b.where()}: run skip=...: say where the skipped lines run")
    with tempfile.TemporaryDirectory(prefix="tvsolve-docs-") as tmp:
        bindir = os.path.join(tmp, ".bin")
        os.mkdir(bindir)
        os.symlink(sys.executable, os.path.join(bindir, "python3"))  # the module's own
        for name in LINKED:
            target = build if name == "build" else os.path.join(root, name)
            os.symlink(target, os.path.join(tmp, name))
        env = environment(build, bindir, tmp)
        previous = None
        python_blocks = []
        for b in blocks:
            if b.kind is None:
                continue
            if b.kind == "file":
                check_file(b, root, errors)
            elif b.kind == "excerpt":
                check_excerpt(b, root, errors)
            elif b.kind == "output":
                check_output(b, previous, tmp, errors)
            elif b.kind == "run":
                if RUNNABLE[b.lang] == "sh":
                    run_sh(b, tmp, env, errors)
                elif RUNNABLE[b.lang] == "toml":
                    run_toml(b, tmp, env, errors)
                else:
                    python_blocks.append(b)
                previous = b
        if python_blocks:
            run_python(python_blocks, tmp, env, errors)
    return errors


def self_test(root, build):
    """The checker must pass tests/docs/good.md and report every block of tests/docs/broken.md
    that says `BROKEN` in its marker's line or its own text."""
    good = check_page("tests/docs/good.md", root, build)
    bad = check_page("tests/docs/broken.md", root, build)
    with open(os.path.join(root, "tests/docs/broken.md"), encoding="utf-8") as f:
        lines = f.read().split("\n")
    expected = [f"tests/docs/broken.md:{i}" for i, l in enumerate(lines, 1) if "(BROKEN)" in l]
    reported = " ".join(bad)
    failures = [f"good.md: {e}" for e in good]
    for where in expected:
        # A broken block is reported at its fence, the line after the one that says BROKEN,
        # or the line itself (a prose value).
        n = int(where.rsplit(":", 1)[1])
        near = [f"tests/docs/broken.md:{k}" for k in (n, n + 1, n + 2)]
        if not any(re.search(re.escape(w) + r"\b", reported) for w in near):
            failures.append(f"{where}: the broken example here was not reported")
    print("\n".join(bad))
    print(f"self-test: {len(bad)} reports on broken.md ({len(expected)} broken examples), "
          f"{len(good)} on good.md")
    return failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", required=True)
    parser.add_argument("--build", required=True)
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--list", action="store_true",
                        help="only list each block's place, language and marker; run nothing")
    parser.add_argument("--numbers", action="store_true",
                        help="only list prose lines with a measurement-like number and no value marker")
    parser.add_argument("--values-only", action="store_true",
                        help="only check the pages' value markers; run no block")
    parser.add_argument("pages", nargs="*")
    args = parser.parse_args()
    root, build = os.path.abspath(args.root), os.path.abspath(args.build)
    if args.list or args.numbers:
        for page in args.pages:
            if args.list:
                for b in read_blocks(page, root):
                    print(f"{b.where()}: {b.lang or '(unlabelled)'}: "
                          f"{'<!-- ' + b.marker + ' -->' if b.marker else '(no marker)'}")
            else:
                list_numbers(page, root)
        return
    errors = self_test(root, build) if args.self_test else []
    for page in args.pages:
        if args.values_only:
            check_values(page, root, errors)
        else:
            errors += check_page(page, root, build)
    for e in errors:
        print(e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
