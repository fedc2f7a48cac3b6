#!/usr/bin/env python3
# The budget curve's table: per learner of budget3591-trials.csv (label first, the sweep's
# columns), the trials won within each budget with Wilson 95% intervals, and the median
# episodes of the won trials. Usage: /usr/bin/python3 curve.py TRIALS.csv > curve.md
import csv
import math
import statistics
import sys

BUDGETS = (500, 1000, 2000, 4000, 6000)


def wilson(k, n, z=1.959963984540054):
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (c - h) / d, (c + h) / d


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    labels = list(dict.fromkeys(r["setting"] for r in rows))
    print("| learner | " + " | ".join(f"won within {b:,}" for b in BUDGETS)
          + " | median episodes of the won |")
    print("|---|" + "---|" * len(BUDGETS) + "---:|")
    for lab in labels:
        r = [x for x in rows if x["setting"] == lab]
        won = [int(x["epochs_to_success"]) for x in r if x["success"] == "1"]
        cells = []
        for b in BUDGETS:
            k = sum(e <= b for e in won)
            lo, hi = wilson(k, len(r))
            cells.append(f"{k}/{len(r)} [{lo:.2f}, {hi:.2f}]")
        med = f"{statistics.median(won):g}" if won else "–"
        print(f"| `{lab}` | " + " | ".join(cells) + f" | {med} |")


if __name__ == "__main__":
    main()
