#!/usr/bin/env python3
# Issue 31, item 3, after phase 13 (session 16): when do trials hold, and how often? Reads the
# epochs.csv of `cac train` runs (outcome "success" = a held episode: 20 s, upright over the last
# 10 s) and prints per trial its episodes, whether it won (three held in a row), its first held
# episode, its held count and the share of held episodes and of track ends over its last 500
# episodes; then, pooled, the share of held episodes and of held episodes after a held one.
# Usage: /usr/bin/python3 held.py RUN_DIR...
import csv
import os
import statistics
import sys


def main():
    print("| trial | episodes | won | first held | held | held, last 500 | track, last 500 |")
    print("|---|---:|---|---:|---:|---:|---:|")
    total = held_total = after = both = 0
    firsts, waits = [], []
    for d in sys.argv[1:]:
        with open(os.path.join(d, "epochs.csv")) as f:
            ep = list(csv.DictReader(f))
        held = [r["outcome"] == "success" for r in ep]
        n = len(ep)
        won = n >= 3 and all(held[-3:])
        first = held.index(True) + 1 if any(held) else None
        tail = ep[-500:]
        print(f"| {os.path.basename(d)} | {n} | {'yes' if won else 'no'} | {first or '–'} |"
              f" {sum(held)} | {sum(r['outcome'] == 'success' for r in tail) / len(tail):.3f} |"
              f" {sum(r['failure'] == 'track' for r in tail) / len(tail):.2f} |")
        total += n
        held_total += sum(held)
        for a, b in zip(held, held[1:]):
            after += a
            both += a and b
        if first:
            firsts.append(first)
            if won:
                waits.append(n - first)
    print()
    print(f"Pooled: {held_total} of {total} episodes held ({held_total / total:.4f}); after a held"
          f" episode the next is held in {both} of {after} ({both / after:.3f}). First held episode:"
          f" median {statistics.median(firsts):g} over {len(firsts)} trials; from it to the win:"
          f" median {statistics.median(waits):g} episodes over {len(waits)} won trials.")


if __name__ == "__main__":
    main()
