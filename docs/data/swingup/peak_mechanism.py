#!/usr/bin/python3
"""Per trial of a swing-up preset's untuned sweep, rerun alone by first_hold.sh: won (episode),
first held episode, held episodes, the signs of the actor's four upright weights (its last four
output weights, on theta, theta_dot, x, x_dot) and the critic's value at the end of the run at
upright at rest, at +-30 deg and hanging (value_map.csv, cart at rest in the middle): does V
peak at upright, and when (docs/swingup.md, "A value code for the critic only").
Usage: docs/data/swingup/peak_mechanism.py RERUN_DIR   (e.g. out/first_hold_peak/cac-boot-swingup-peak)"""
import csv
import json
import math
import pathlib
import sys

TOP_BAND_DEG = 30.0  # the map's theta column nearest +-30 deg: outside the gate's bump (k 16)


def value_at(rows, theta_deg, theta_dot):
    """V of the map's grid point nearest (theta, theta_dot)."""
    best = min(rows, key=lambda r: (abs(float(r["theta"]) - math.radians(theta_deg)),
                                    abs(float(r["theta_dot"]) - theta_dot)))
    return float(best["value"])


def main():
    root = pathlib.Path(sys.argv[1])
    print("trial,won_episode,first_hold,held_episodes,upright_weights,all_four_positive,"
          "V_upright,V_pm30,V_hanging,peak")
    for d in sorted(root.iterdir(), key=lambda p: int(p.name)):
        eps = list(csv.DictReader(open(d / "epochs.csv")))
        held = [int(r["epoch"]) for r in eps if r["outcome"] == "success"]
        won = eps[-1]["epoch"] if len(held) >= 3 and eps[-1]["outcome"] == "success" else ""
        w = json.load(open(d / "policy.json"))["state"]["actor"]["output_weights"]["data"][-4:]
        vm = list(csv.DictReader(open(d / "value_map.csv")))
        v0 = value_at(vm, 0.0, 0.0)
        v30 = 0.5 * (value_at(vm, TOP_BAND_DEG, 0.0) + value_at(vm, -TOP_BAND_DEG, 0.0))
        vh = value_at(vm, 180.0, 0.0)
        print(f"{d.name},{won},{held[0] if held else ''},{len(held)},"
              f"{' '.join(f'{x:+.1f}' for x in w)},{int(all(x > 0 for x in w))},"
              f"{v0:.2f},{v30:.2f},{vh:.2f},{int(v0 > v30 and v0 > vh)}")


if __name__ == "__main__":
    main()
