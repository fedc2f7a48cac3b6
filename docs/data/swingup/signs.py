#!/usr/bin/python3
"""The signs of the actor's four upright weights (on theta, theta_dot, x, x_dot: the last four
of its output weights) at the end of each rerun of first_hold.sh, against whether the trial
had a held episode and whether it won (docs/swingup.md, "The four signs, again").
Usage: docs/data/swingup/signs.py   (from the worktree root, after first_hold.sh and first_hold.py)"""
import csv
import json
import pathlib

RERUNS = pathlib.Path("out/first_hold")


def main():
    rows = list(csv.DictReader(open("docs/data/swingup/first_hold.csv")))
    for algo in dict.fromkeys(r["algo"] for r in rows):
        counts = {"trials": 0, "all four > 0": 0, "won": 0, "won, all four > 0": 0,
                  "held": 0, "held, all four > 0": 0}
        for r in (r for r in rows if r["algo"] == algo):
            policy = json.load(open(RERUNS / algo / r["trial"] / "policy.json"))
            w = policy["state"]["actor"]["output_weights"]["data"][-4:]
            positive = all(x > 0 for x in w)
            won, held = r["won_episode"] != "", r["first_hold_episode"] != ""
            counts["trials"] += 1
            counts["all four > 0"] += positive
            counts["won"] += won
            counts["won, all four > 0"] += won and positive
            counts["held"] += held
            counts["held, all four > 0"] += held and positive
        print(algo, counts)


if __name__ == "__main__":
    main()
