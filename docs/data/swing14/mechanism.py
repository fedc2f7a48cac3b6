#!/usr/bin/env python3
# Issue 31, item 3, phase 9 (session 14): phase 5's per-episode rerun (docs/data/swing12/
# mechanism.py, itself phase 4's, imported) for the labels of this phase's settings file as well
# as phase 5's, so that a critic-only code's trials and the base's, on the same trial seeds, give
# the same rows: the episode's ending, V and the actor signal near upright, the last step's kick
# on the four upright weights.
# Usage: PYTHONPATH=<build>/python /usr/bin/python3 mechanism.py OUT.csv.gz LABEL SEED...
import importlib.util
import os

here = os.path.dirname(os.path.abspath(__file__))
# loaded under a name of its own: it imports phase 4's script as `mechanism`
spec = importlib.util.spec_from_file_location(
    "phase5_mechanism", os.path.join(here, "..", "swing12", "mechanism.py"))
phase5 = importlib.util.module_from_spec(spec)
spec.loader.exec_module(phase5)

if __name__ == "__main__":
    phase5.main(extra=(os.path.join(here, "settings.txt"),))
