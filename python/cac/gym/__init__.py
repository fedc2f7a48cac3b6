"""cac.gym: the suite's learners on any Gymnasium environment, from per-environment presets as
data (presets/gym/*.json): `python3 -m cac train | evaluate | presets` (docs/gymnasium.md).

parts: the observation codes and action mappings, a registry with one entry each;
preset: reading and checking the presets, a generic one built from an environment's spaces;
runner: training and evaluation episodes; files: outputs that never replace an input, a
symlink or a device; cli: the command line.
"""
