#!/usr/bin/env python3
# Phase 14's pools: the three caught learners' trials won within 2,000 episodes on every fresh
# root seed they ran on (3601 and 3621 as --set settings, 3611 and 3631-3651 with CAC under the
# preset's name), per seed and pooled, with Wilson intervals and two-sided Fisher exact tests of
# CAC against the others. Reads the trial CSVs (label first) given as SEED=FILE.
# Usage: /usr/bin/python3 pool.py SEED=CSV...
import csv
import sys

from stats import wilson, fisher

LEARNERS = [("CAC (`cac-bounded-swingup-caught`; on 3601 and 3621 its `--set` setting)",
             ("cac-bounded-swingup-caught", "cac-m0.5-b8-c9")),
            ("critic off (`twin-m0.5-b8-c6`)", ("twin-m0.5-b8-c6",)),
            ("PG (`pg-s0.2-b8-c9`)", ("pg-s0.2-b8-c9",))]
CAP = 2000


def main():
    seeds, counts = [], {}
    for arg in sys.argv[1:]:
        seed, path = arg.split("=", 1)
        seeds.append(seed)
        with open(path) as f:
            for r in csv.DictReader(f):
                for i, (_, labels) in enumerate(LEARNERS):
                    if r["setting"] in labels:
                        won = r["success"] == "1" and int(r["epochs_to_success"]) <= CAP
                        c = counts.setdefault((i, seed), [0, 0])
                        c[0] += won
                        c[1] += 1
    print("| learner | " + " | ".join(seeds) + " | pooled | Fisher p against CAC |")
    print("|---|" + "---:|" * len(seeds) + "---|---:|")
    pooled = []
    for i, (name, _) in enumerate(LEARNERS):
        cells = [f"{counts[(i, s)][0]}/{counts[(i, s)][1]}" if (i, s) in counts else "–"
                 for s in seeds]
        k = sum(counts[(i, s)][0] for s in seeds if (i, s) in counts)
        n = sum(counts[(i, s)][1] for s in seeds if (i, s) in counts)
        pooled.append((k, n))
        p = "" if i == 0 else f"{fisher(pooled[0][0], pooled[0][1], k, n):.3g}"
        print(f"| {name} | " + " | ".join(cells) + f" | {k}/{n} {wilson(k, n)} | {p} |")
    won16 = sum(1 for s in seeds if (0, s) in counts and counts[(0, s)][0] >= 16)
    print()
    print(f"CAC reached the goal's 16 of 20 on {won16} of {len(seeds)} fresh root seeds.")


if __name__ == "__main__":
    main()
