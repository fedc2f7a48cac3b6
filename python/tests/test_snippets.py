"""Every Python snippet of README.md and docs/python.md that is a program (it starts with
`import cac`) runs, and what it prints is what its comment says: `cac train --seed 1`'s epochs
to success."""

import contextlib
import io
import json
import os
import re

import pytest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
PAGES = ("README.md", os.path.join("docs", "python.md"))


def programs(page):
    with open(os.path.join(ROOT, page)) as f:
        text = f.read()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    return [b for b in blocks if re.match(r"(#[^\n]*\n)*import cac\n", b)]


@pytest.fixture(scope="module")
def train_seed1(tmp_path_factory):
    import subprocess

    from conftest import cac_binary

    out = tmp_path_factory.mktemp("seed1")
    subprocess.run([cac_binary(), "train", "--seed", "1", "--quiet", "--out", str(out)],
                   check=True)
    with open(out / "result.json") as f:
        return json.load(f)["epochs_to_success"]


@pytest.mark.parametrize("page", PAGES)
def test_snippets_print_what_their_comments_say(page, train_seed1):
    blocks = programs(page)
    assert blocks, f"{page} has no runnable snippet"
    for code in blocks:
        assert "cac train --seed 1" in code or "print(epoch)" in code, code
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, page, "exec"), {"__name__": "__snippet__"})
        lines = printed.getvalue().split()
        assert lines, f"a snippet of {page} printed nothing"
        # The last number printed is the trial's epochs to success, as `cac train --seed 1`.
        assert int(lines[-1]) == train_seed1, (page, lines)
