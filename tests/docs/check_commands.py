#!/usr/bin/env python3
"""Every shell command that README.md, docs/*.md and presets/README.md show runs as written.

The commands are the lines of the fenced code blocks (```, ```sh, ```bash, ```console) that
start with a command this project documents (`cac ...`, `build/...`, `scripts/...`,
`python3 ...`, `mpirun`, `srun`, `sbatch`, `cmake`, `ctest`, `pip`, `apt-get`, `examples/...`,
`docs/data/...`, `printf ... |`, `(cd ...)`, or a `for` loop), after `VAR=value` prefixes and a `$ ` prompt; a line ending
in a backslash continues on the next, a `for` loop runs to its `done`, a trailing `# comment`
is not part of the command, and a line such as `cac sweep: 412/2000 trials` (a word and a
colon) is output. A line of assignments alone (`D=0.04,0.02`) is kept and prefixed to the
block's later commands.

tests/docs/commands.tsv says, for each (document, command), one of
  run [CHECK]               run as written; it must exit 0 and then CHECK (a shell command in
                            the same folder, e.g. a grep of the outcome the text states, of
                            the command's stdout in last.out or stderr in last.err) too;
                            `run exit N [CHECK]`: it must exit N (then CHECK);
  run-smaller REPLACEMENT   a long command (its document states its time and outcome): the
                            test runs REPLACEMENT, the same command with smaller arguments (or
                            with the document's placeholder filled in);
  skip REASON               cannot run here (a package index, a cluster, root, hours of CPU).
A command in the docs without an entry fails the test, and so does an entry whose command is
no longer in its document. The runnable commands of one document run in document order in one
scratch folder, BUILD_DIR/test_out/docs/DOC/, where `cac` (on PATH) is BUILD_DIR/apps/cac and
`build` is BUILD_DIR, `python3` is the interpreter running this script (with BUILD_DIR/python on
PYTHONPATH), and docs/, scripts/, examples/, presets/ are a scratch copy of the source's: no
command writes into the source tree. $CAC_SRC names the source folder for replacements.
Budget: about 90 s on 2 loaded cores; anything heavier is run-smaller or skip.

Usage: check_commands.py SOURCE_DIR BUILD_DIR [--list]. Exit 0 if every command is accounted
for and every run succeeds; 1 with one line per problem. --list prints the commands found.
"""
import os
import re
import shutil
import subprocess
import sys
import time

STARTS = ("cac", "build/", "scripts/", "python3", "mpirun", "srun", "sbatch", "cmake", "ctest",
          "pip", "apt-get", "examples/", "docs/data/", "for", "printf", "(cd")
ASSIGN = r"[A-Za-z_]\w*=(?:\"[^\"]*\"|'[^']*'|\S*)"
START_RE = re.compile(r"^(?:%s\s+)*(?:%s)" % (
    ASSIGN, "|".join(re.escape(s) if s.endswith("/") else re.escape(s) + r"(?=\s|$)"
                     for s in STARTS)))
OUTPUT_RE = re.compile(r"^[\w./-]+( [\w-]+)?:(\s|$)")  # `cac: error: ...`, `cac sweep: 4/20 ...`
SETTING_RE = re.compile(r"^(?:%s\s*;?\s*)+$" % ASSIGN)
FENCE_RE = re.compile(r"^\s*```\s*(\w*)")
SHELL_FENCES = ("", "sh", "bash", "console", "shell")
COPIED = ("docs", "scripts", "examples", "presets")
TIMEOUT_S = 120


def strip_comment(line):
    """The command without a trailing `# comment` (a # after a space, outside quotes)."""
    quote = None
    for i, c in enumerate(line):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip()
    return line.rstrip()


def normal(command):
    return " ".join(command.split())


def extract(root, doc):
    """[(line number, command, settings before it in its block)] of one document."""
    with open(os.path.join(root, doc), encoding="utf-8") as f:
        lines = f.read().split("\n")
    found = []
    fence = None
    settings = []
    pending = None  # (line number, text so far, loop?)
    for number, raw in enumerate(lines, 1):
        m = FENCE_RE.match(raw)
        if m:
            fence = None if fence is not None else m.group(1)
            settings, pending = [], None
            continue
        if fence is None or fence not in SHELL_FENCES:
            continue
        line = strip_comment(raw.strip())
        if pending:
            start, text, loop = pending
            if text.endswith("\\"):
                text = text[:-1].rstrip() + " " + line
            else:
                text += "\n" + line
            if text.endswith("\\") or (loop and not re.search(r"(^|[;\s])done$", line)):
                pending = (start, text, loop)
            else:
                found.append((start, text, list(settings)))
                pending = None
            continue
        if line.startswith("$ "):
            line = line[2:]
        if not line or OUTPUT_RE.match(line):
            continue
        if SETTING_RE.match(line):
            settings.append(line)
            continue
        if not START_RE.match(line):
            continue
        loop = line.startswith("for ") and not re.search(r"(^|[;\s])done$", line)
        if line.endswith("\\") or loop:
            pending = (number, line, loop)
        else:
            found.append((number, line, list(settings)))
    return found


def read_manifest(path):
    """{(doc, command): (action, argument, line number)}; problems as lines."""
    entries, problems = {}, []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) < 3 or fields[2] not in ("run", "run-smaller", "skip"):
                problems.append(f"{path}:{number}: expected DOC<TAB>COMMAND<TAB>run|run-smaller|"
                                "skip[<TAB>ARGUMENT]")
                continue
            doc, command, action = fields[0], normal(fields[1]), fields[2]
            argument = "\t".join(fields[3:])
            if action != "run" and not argument.strip():
                problems.append(f"{path}:{number}: {action} needs an argument "
                                "(the smaller command, or the reason to skip)")
            if (doc, command) in entries:
                problems.append(f"{path}:{number}: a second entry for {doc}: {command}")
            entries[(doc, command)] = (action, argument, number)
    return entries, problems


def prepare(source, build, scratch_root):
    """The scratch copy of the source's folders and the PATH shim; the environment."""
    tree = os.path.join(scratch_root, "_tree")
    shim = os.path.join(scratch_root, "_bin")
    for d in (tree, shim):
        shutil.rmtree(d, ignore_errors=True)
    os.makedirs(shim)
    for d in COPIED:
        shutil.copytree(os.path.join(source, d), os.path.join(tree, d), symlinks=True,
                        ignore=shutil.ignore_patterns("img", "__pycache__"))
    os.symlink(os.path.join(build, "apps", "cac"), os.path.join(shim, "cac"))
    os.symlink(sys.executable, os.path.join(shim, "python3"))
    env = dict(os.environ)
    env["PATH"] = shim + os.pathsep + env.get("PATH", "")
    env["CAC_SRC"] = source
    env["CAC_BUILD"] = build
    env["PYTHONPATH"] = os.path.join(build, "python")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    return tree, env


def scratch_for(scratch_root, tree, build, doc):
    folder = os.path.join(scratch_root, doc.replace("/", "_"))
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    os.symlink(build, os.path.join(folder, "build"))
    for d in COPIED:
        os.symlink(os.path.join(tree, d), os.path.join(folder, d))
    return folder


def run(command, folder, env, status, check):
    begin = time.monotonic()
    try:
        for text, want in ((command, status), (check, 0)):
            if not text:
                continue
            p = subprocess.run(["bash", "-c", text], cwd=folder, env=env,
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=TIMEOUT_S)
            if text is command:  # for the check to read
                for name, data in (("last.out", p.stdout), ("last.err", p.stderr)):
                    with open(os.path.join(folder, name), "wb") as f:
                        f.write(data)
            if p.returncode != want:
                tail = (p.stdout + p.stderr).decode(errors="replace").strip().split("\n")[-5:]
                what = "" if text is command else f"the check `{check}`: "
                return (time.monotonic() - begin,
                        f"{what}exit {p.returncode}, expected {want}: " + " | ".join(tail))
        return time.monotonic() - begin, None
    except subprocess.TimeoutExpired:
        return time.monotonic() - begin, f"still running after {TIMEOUT_S} s"


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 2:
        print(__doc__.strip().split("\n")[-3])
        return 2
    source, build = (os.path.abspath(a) for a in args)
    manifest = os.path.join(source, "tests", "docs", "commands.tsv")
    docs = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(source, "docs"))
                                  if f.endswith(".md")) + ["presets/README.md"]
    found = {doc: extract(source, doc) for doc in docs}
    if "--list" in sys.argv:
        for doc in docs:
            for number, command, _ in found[doc]:
                print(f"{doc}:{number}\t{normal(command)}")
        return 0
    entries, problems = read_manifest(manifest)
    seen = set()
    for doc in docs:
        for number, command, _ in found[doc]:
            command = normal(command)
            seen.add((doc, command))
            if (doc, command) not in entries:
                problems.append(f"{doc}:{number}: `{command}` is in no entry of "
                                f"tests/docs/commands.tsv: add the line '{doc}<TAB>{command}"
                                "<TAB>run' (or run-smaller COMMAND, or skip REASON)")
    for (doc, command), (_, _, number) in entries.items():
        if (doc, command) not in seen:
            problems.append(f"tests/docs/commands.tsv:{number}: `{command}` is no longer a "
                            f"command of {doc}: remove or update the entry")
    scratch_root = os.path.join(build, "test_out", "docs")
    os.makedirs(scratch_root, exist_ok=True)
    tree, env = prepare(source, build, scratch_root)
    counts = {"run": 0, "run-smaller": 0, "skip": 0}
    begin = time.monotonic()
    for doc in docs:
        folder = None
        done = set()
        for number, written, settings in found[doc]:
            command = normal(written)
            entry = entries.get((doc, command))
            if entry is None or command in done:
                continue
            done.add(command)
            action, argument, _ = entry
            counts[action] += 1
            if action == "skip":
                print(f"skip        {doc}:{number}: {command}\n            ({argument})")
                continue
            folder = folder or scratch_for(scratch_root, tree, build, doc)
            text = written if action == "run" else argument
            status, check = 0, ""
            if action == "run":
                m = re.match(r"^exit (\d+)(?:\t(.*))?$", argument.strip())
                status, check = (int(m.group(1)), m.group(2) or "") if m else (0, argument)
            took, failure = run("\n".join(settings + [text]), folder, env, status, check)
            print(f"{action:<11} {doc}:{number}: {normal(text)}  [{took:.1f} s]")
            if failure:
                problems.append(f"{doc}:{number}: `{normal(text)}`: {failure}")
    for p in problems:
        print("FAIL " + p)
    total = sum(len(v) for v in found.values())
    print(f"check_commands: {total} commands in {len(docs)} documents: {counts['run']} run, "
          f"{counts['run-smaller']} run smaller, {counts['skip']} skipped; {len(problems)} "
          f"problem(s); {time.monotonic() - begin:.0f} s")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
