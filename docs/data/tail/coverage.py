#!/usr/bin/python3
"""How often the sweep's 95% intervals hold what they claim, on real epoch distributions.

The population: the 8,000 trials each of cac-rbf-boot-ct and cac-rbf-ct on root seed 3111
(confirm-s3111-trials.csv.gz). K times, draw n of each arm's trials without replacement (numpy,
seed below; n / 8,000 is small, so the draws are nearly independent; a trial twice is refused by
`cac summarize`), write them as two trials.csv files, and let `cac summarize` compute what a sweep
reports: each arm's median epochs with its bootstrap interval and the median ratio with its
interval. Count how often each interval contains the population's value (the median of the
8,000, the ratio of the two medians). A calibrated 95% interval covers about 95% of the time;
the binomial spread of K draws is printed beside it.

    /usr/bin/python3 docs/data/tail/coverage.py CAC_BIN [K] [N]     (default K 400, N 200)
"""

import gzip
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ARMS = ("cac-rbf-boot-ct", "cac-rbf-ct")
LABELS = ("A", "B")
NUM = r"([0-9.]+|>[0-9.]+|<[0-9.]+)"


def load():
    rows = {a: [] for a in ARMS}
    with gzip.open(os.path.join(HERE, "confirm-s3111-trials.csv.gz"), "rt") as f:
        header = f.readline()
        for line in f:
            rows[line.split(",", 1)[0]].append(line)
    return header, rows


def epochs(line):
    p = line.rstrip("\n").split(",")
    return float(p[5]) if p[4] == "1" else math.inf


def median(values):  # type 7, as cac's quantile
    v = sorted(values)
    h = (len(v) - 1) * 0.5
    lo = math.floor(h)
    return v[lo] if lo + 1 >= len(v) else v[lo] + (h - lo) * (v[lo + 1] - v[lo])


def number(text):
    return float(text.lstrip("<>"))


def main():
    cac = sys.argv[1]
    k = int(sys.argv[2]) if len(sys.argv) > 2 else 400
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 200
    header, rows = load()
    pop = {a: median([epochs(r) for r in rows[a]]) for a in ARMS}
    ratio = pop[ARMS[0]] / pop[ARMS[1]]
    rng = np.random.default_rng(20261224)
    hits = {"A": 0, "B": 0, "ratio": 0}
    widths = {"A": [], "B": [], "ratio": []}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(k):
            files = []
            for arm, label in zip(ARMS, LABELS):
                pick = rng.choice(len(rows[arm]), n, replace=False)
                path = os.path.join(tmp, label + ".csv")
                with open(path, "w") as f:
                    f.write(header)
                    f.writelines(rows[arm][j] for j in pick)
                files.append(f"{label}={path}")
            out = subprocess.run([cac, "summarize", *files, "--max-epochs", "40000", "--seed",
                                  str(i + 1), "--baseline", "A"], check=True,
                                 capture_output=True, text=True).stdout
            for label in LABELS:
                m = re.search(rf"^\| {label} \| [^|]+\| [^|]+\| [^|]+\| {NUM} \[{NUM}, {NUM}\]",
                              out, re.M)
                lo, hi = number(m.group(2)), number(m.group(3))
                hits[label] += lo <= pop[ARMS[LABELS.index(label)]] <= hi
                widths[label].append(hi - lo)
            m = re.search(rf"^\| [^|]+\| B \| {NUM} \[{NUM}, {NUM}\]", out, re.M)
            lo, hi = number(m.group(2)), number(m.group(3))
            hits["ratio"] += lo <= ratio <= hi
            widths["ratio"].append(hi - lo)
    spread = 1.96 * math.sqrt(0.95 * 0.05 / k)
    print(f"{k} draws of {n} trials per arm from 8,000 (root seed 3111, dt 0.01); a calibrated "
          f"95% interval covers 0.95 +- {spread:.3f} (binomial, 95%) of the draws\n")
    print("| interval (cac summarize) | population value | coverage | median width |")
    print("|---|---:|---:|---:|")
    for key, name, value in (("A", f"median epochs, {ARMS[0]}", pop[ARMS[0]]),
                             ("B", f"median epochs, {ARMS[1]}", pop[ARMS[1]]),
                             ("ratio", f"median ratio {ARMS[0]} / {ARMS[1]}", ratio)):
        print(f"| {name} | {value:.4g} | {hits[key] / k:.3f} | {median(widths[key]):.3g} |")


if __name__ == "__main__":
    main()
