#!/usr/bin/env python3
# Phase 14: where the caught schedule latched. Reads the epochs.csv of `cac train` runs of a
# caught learner (outcome "success" = a held episode: 20 s, upright over the last 10 s; return =
# the summed cos(theta) dt reward) and prints per trial its episodes, whether it won (three held
# in a row), the latch (the first episode with return >= G*, after which the step is the caught
# one), whether that episode was held, its first held episode, and the held share before and
# after the latch; then the won trials' episodes from the latch to the win.
# Usage: /usr/bin/python3 latch.py G_STAR RUN_DIR...
import csv
import os
import statistics
import sys


def main():
    g_star = float(sys.argv[1])
    print("| trial | episodes | won | latch (G >= G*) | latch held | first held |"
          " held before the latch | held after |")
    print("|---|---:|---|---:|---|---:|---:|---:|")
    waits, latched, at_held, never = [], 0, 0, 0
    for d in sys.argv[2:]:
        with open(os.path.join(d, "epochs.csv")) as f:
            ep = list(csv.DictReader(f))
        held = [r["outcome"] == "success" for r in ep]
        n = len(ep)
        won = n >= 3 and all(held[-3:])
        latch = next((i for i, r in enumerate(ep) if float(r["return"]) >= g_star), None)
        first = held.index(True) + 1 if any(held) else None
        if latch is None:
            never += 1
            before, after = f"{sum(held)}/{n}", "–"
        else:
            latched += 1
            at_held += held[latch]
            before = f"{sum(held[:latch])}/{latch}"
            rest = held[latch + 1:]
            after = f"{sum(rest)}/{len(rest)}"
            if won:
                waits.append(n - (latch + 1))
        print(f"| {os.path.basename(d.rstrip('/'))} | {n} | {'yes' if won else 'no'} |"
              f" {latch + 1 if latch is not None else '–'} |"
              f" {('yes' if held[latch] else 'no') if latch is not None else '–'} |"
              f" {first or '–'} | {before} | {after} |")
    print()
    print(f"{latched} of {latched + never} trials latched, {at_held} of them at a held episode;"
          f" {never} never reached G* = {g_star:g}.")
    if waits:
        print(f"The won trials won a median of {statistics.median(waits):g} episodes after the"
              f" latch ({min(waits)}-{max(waits)}).")


if __name__ == "__main__":
    main()
