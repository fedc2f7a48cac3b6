#!/usr/bin/env python3
"""Every repository path that README.md, docs/*.md and presets/README.md name must exist.

A path is a word that starts with one of the repository's top-level folders (`core/...`,
`docs/...`), a top-level file (`BENCHMARKS.md`), or a relative Markdown link. Brace lists
(`core/actor.{h,cpp}`) are expanded and globs (`tests/*_test.cpp`) must match a file;
placeholders (`presets/NAME.json`, `<name>`) are not paths. The docs must also stand alone:
no pointer into the workplace's `../shared` folder.
Usage: check_paths.py SOURCE_DIR. Exit 0 if all exist, 1 with one line per missing path.
"""
import glob
import itertools
import os
import re
import sys

TOP_FOLDERS = ("apps", "base", "bench", "cmake", "core", "docs", "examples", "presets", "python",
               "render", "scripts", "sim", "tasks", "tests", ".ci")
TOP_FILES = ("README.md", "CHANGELOG.md", "BENCHMARKS.md", "CITATION.cff", "LICENSE",
             "CMakeLists.txt", "setup.py", "pyproject.toml")
# A word that is not yet part of a longer path: it starts after a space, a quote, a bracket...
PATH_RE = re.compile(r"(?<![\w./~$-])((?:%s)/[\w./*{},+<>-]*)" %
                     "|".join(re.escape(f) for f in TOP_FOLDERS))
FILE_RE = re.compile(r"(?<![\w./~$-])(%s)(?![\w/-])" % "|".join(re.escape(f) for f in TOP_FILES))
LINK_RE = re.compile(r"\]\(([^)\s]+)\)")
SHARED_RE = re.compile(r"\.\./shared|(?<![\w/])shared/(?:spec|seeds|third_party|hooks)")
# Placeholders of a missing path: NAME, DIR, LABEL (a word in capitals), T (a one-letter
# segment), <name>, $VAR.
PLACEHOLDER_RE = re.compile(r"(?<![A-Za-z])[A-Z]{2,}(?![a-z])|(^|/)[A-Z](\.|/|$)|<|\$")


def expand_pairs(path):
    """`dir/name.h/.cpp` names the pair dir/name.h and dir/name.cpp."""
    m = re.match(r"^(.*/)?([^/]+)\.(\w+)/\.(\w+)$", path)
    if not m:
        return [path]
    stem = (m.group(1) or "") + m.group(2)
    return [f"{stem}.{m.group(3)}", f"{stem}.{m.group(4)}"]


def expand_braces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    head, tail = path[:m.start()], path[m.end():]
    return list(itertools.chain.from_iterable(
        expand_braces(head + alt + tail) for alt in m.group(1).split(",")))


def exists(root, path):
    for p in itertools.chain.from_iterable(expand_braces(q) for q in expand_pairs(path)):
        full = os.path.join(root, p)
        if any(c in p for c in "*?["):
            if not glob.glob(full):
                return False
        elif not os.path.exists(full):
            return False
    return True


def clean(path):
    path = path.split("#", 1)[0]
    return path.rstrip(".,:;)")


def check_file(root, doc):
    problems = []
    with open(os.path.join(root, doc), encoding="utf-8") as f:
        lines = f.read().split("\n")
    doc_dir = os.path.dirname(doc)
    for number, line in enumerate(lines, 1):
        if SHARED_RE.search(line):
            problems.append(f"{doc}:{number}: points into ../shared, outside the repository")
        found = [(clean(m.group(1)), root) for m in PATH_RE.finditer(line)]
        found += [(m.group(1), root) for m in FILE_RE.finditer(line)]
        for m in LINK_RE.finditer(line):
            target = clean(m.group(1))
            if not target or re.match(r"^[a-z]+:", target) or target.startswith("#"):
                continue
            found.append((os.path.normpath(os.path.join(doc_dir, target)), root))
        for path, base in found:
            if not path or path.endswith("/") and path.count("/") == 1 and \
                    path[:-1] in TOP_FOLDERS:
                continue
            if not exists(base, path.rstrip("/")) and not PLACEHOLDER_RE.search(path):
                problems.append(f"{doc}:{number}: {path} does not exist")
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    docs = ["README.md", "presets/README.md"]
    docs += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    problems = []
    for doc in docs:
        problems += check_file(root, doc)
    for p in problems:
        print(p)
    print(f"check_paths: {len(docs)} documents, {len(problems)} missing path(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
