#!/usr/bin/env python3
# Summarizes measure.py's epochs.csv (issue 24's mechanism measurement): per learner and window
# of epochs, the actor signal's terminal value, its mean and std in the last second before a
# failure and elsewhere, what the last second adds up to, V, and the actor step |dw|.
#
# Usage: /usr/bin/python3 analyze.py epochs.csv summary.csv
import csv
import gzip
import math
import statistics
import sys

TAIL_STEPS = 100  # the last second at dt 0.01 (measure.py's TAIL_S / DT)
# windows of epochs: the catch (the first epochs, V near its init) and later
WINDOWS = [(1, 10), (11, 50), (51, 200)]


def median(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return statistics.median(xs) if xs else math.nan


def mean(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return sum(xs) / len(xs) if xs else math.nan


def read(path):  # measure.py's and decompose.py's outputs, gzipped when named .gz
    return (gzip.open if path.endswith(".gz") else open)(path, "rt", newline="")


def main():
    rows = list(csv.DictReader(read(sys.argv[1])))
    for r in rows:
        for k in r:
            if k not in ("learner", "outcome", "failure", "w"):
                r[k] = float(r[k]) if r[k] != "" else math.nan
    learners = list(dict.fromkeys(r["learner"] for r in rows))
    out = []
    for label in learners:
        for lo, hi in WINDOWS:
            sel = [r for r in rows if r["learner"] == label and lo <= r["epoch"] <= hi]
            # every failure; "rest" (the steps before the last second) exists in the longer ones
            fails = [r for r in sel if r["outcome"] == "fail" and r["steps"] >= 2]
            if not sel:
                continue
            # what the last second before a failure sends the actor: the tail's sum plus the
            # terminal step, against the same number of steps elsewhere in the epoch
            tail_total = [
                r["tail_mean"] * min(TAIL_STEPS, r["steps"] - 1) + r["sig_terminal"] for r in fails
            ]
            rest_per_s = [r["rest_mean"] * TAIL_STEPS for r in fails]
            snr_tail = [r["tail_mean"] / r["tail_std"] for r in fails if r["tail_std"] > 0]  # nan: none
            snr_rest = [r["rest_mean"] / r["rest_std"] for r in fails if r["rest_std"] > 0]
            out.append(
                {
                    "learner": label,
                    "epochs": f"{lo}-{hi}",
                    "n_epochs": len(sel),
                    "n_fail": len(fails),
                    "n_fail_gt1s": sum(1 for r in fails if r["steps"] > TAIL_STEPS + 1),
                    "angle_share": mean([1.0 if r["failure"] == "angle" else 0.0 for r in fails]),
                    "median_steps": median([r["steps"] for r in sel]),
                    "terminal_median": median([r["sig_terminal"] for r in fails]),
                    "tail_mean_median": median([r["tail_mean"] for r in fails]),
                    "tail_std_median": median([r["tail_std"] for r in fails]),
                    "rest_mean_median": median([r["rest_mean"] for r in fails]),
                    "rest_std_median": median([r["rest_std"] for r in fails]),
                    "snr_tail_median": median(snr_tail),
                    "snr_rest_median": median(snr_rest),
                    "last_second_total_median": median(tail_total),
                    "last_second_total_negative_share": mean(
                        [1.0 if t < 0 else 0.0 for t in tail_total]
                    ),
                    "rest_per_second_median": median(rest_per_s),
                    "epoch_sum_median": median([r["sig_sum"] for r in fails]),
                    "v_first_median": median([r["v_first"] for r in sel]),
                    "v_tail_median": median([r["v_tail_mean"] for r in fails]),
                    "dw_median": median([r["dw"] for r in sel]),
                    "dw_per_s_median": median([r["dw"] / (r["steps"] * 0.01) for r in sel]),
                    "w_norm_median": median([r["w_norm"] for r in sel]),
                }
            )
    with open(sys.argv[2], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(out[0].keys()))
        w.writeheader()
        for r in out:
            w.writerow({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in r.items()})


if __name__ == "__main__":
    main()
