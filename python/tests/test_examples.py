"""examples/train_cartpole.py on a fresh machine (no matplotlib needed): it learns, prints its
curve and saves it with the policy where it says."""

import os
import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def test_train_cartpole_prints_its_curve_and_where_it_saved(tmp_path):
    out = tmp_path / "run"
    p = subprocess.run([sys.executable, str(EXAMPLES / "train_cartpole.py"), "--seed", "1",
                        "--out", str(out)], capture_output=True, text=True, env=dict(os.environ),
                       cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert "solved after" in p.stdout
    assert "#" in p.stdout  # the text curve
    for name in ("curve.csv", "policy.json"):
        assert (out / name).is_file()
        assert str(out / name) in p.stdout
    rows = (out / "curve.csv").read_text().strip().splitlines()
    assert rows[0] == "epoch,balanced_s" and len(rows) > 3
