"""The registered parts of a per-environment preset: observation codes (what the learner sees)
and action mappings (what the environment gets), one registry entry each.

A part is built from its preset section (a dict, untrusted: every key and value is checked and a
bad one raises PresetError naming it) and the environment's space. A code has `units` and
`encode(obs)`; an action mapping has `action_dim` (the learner's outputs) and `action(a)`.
New parts: a class with the same constructor, decorated with @code("kind") or @action("kind").
"""

import math

import numpy as np

from cac import _cac

CODES = {}
ACTIONS = {}


class PresetError(ValueError):
    """A bad preset value: the message names the file or flag and the key."""


def code(kind):
    def register(cls):
        cls.kind = kind
        CODES[kind] = cls
        return cls

    return register


def action(kind):
    def register(cls):
        cls.kind = kind
        ACTIONS[kind] = cls
        return cls

    return register


def build(table, what, spec, space, where):
    """The part of `table` that spec["kind"] names, built on `space`."""
    if not isinstance(spec, dict):
        raise PresetError(f"{where}: {what} must be an object with a 'kind'")
    kind = spec.get("kind")
    if kind not in table:
        raise PresetError(f"{where}.kind: unknown {what} {_show(kind)} ({' | '.join(sorted(table))})")
    return table[kind](spec, space, where)


def _show(v):
    text = repr(v)
    return text if len(text) <= 60 else text[:57] + "..."


def check_keys(spec, allowed, where):
    unknown = sorted(set(spec) - set(allowed))
    if unknown:
        raise PresetError(f"{where}.{unknown[0]}: unknown key (allowed: {', '.join(allowed)})")


def integer(v, where, low, high):
    if isinstance(v, bool) or not isinstance(v, int) or not low <= v <= high:
        raise PresetError(f"{where}: {_show(v)} is not an integer in [{low}, {high}]")
    return v


def number(v, where, positive=False):
    try:
        ok = not isinstance(v, bool) and isinstance(v, (int, float)) and math.isfinite(v)
    except OverflowError:  # an integer beyond any double
        ok = False
    if not ok:
        raise PresetError(f"{where}: {_show(v)} is not a finite number")
    if positive and not v > 0:
        raise PresetError(f"{where}: {_show(v)} must be > 0")
    return float(v)


def box_dims(space, what, where):
    """The size of a 1-D Box space, else PresetError."""
    shape = getattr(space, "shape", None)
    if type(space).__name__ != "Box" or shape is None or len(shape) != 1:
        raise PresetError(f"{where}: the {what} space {space} is not a 1-D Box")
    return int(shape[0])


def space_range(space, i, where):
    """(low, high) of component i of a Box, finite, else PresetError."""
    lo, hi = float(space.low[i]), float(space.high[i])
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise PresetError(f"{where}: the observation space bounds input {i} by ({lo:g}, {hi:g}); "
                          "give a finite range")
    return lo, hi


def pair(v, where):
    if not (isinstance(v, list) and len(v) == 2):
        raise PresetError(f"{where}: {_show(v)} is not a [low, high] pair")
    lo, hi = number(v[0], where + "[0]"), number(v[1], where + "[1]")
    if not lo < hi:
        raise PresetError(f"{where}: low {lo:g} is not below high {hi:g}")
    return lo, hi


class Inputs:
    """The observation's components an axis reads: an input (`"input": i`) or an angle from a
    (cos, sin) pair (`"angle": [i_cos, i_sin]`, θ = atan2(sin, cos) in (−π, π])."""

    def __init__(self, axes, dims, where):
        self.index, self.cos, self.sin, self.is_angle = [], [], [], []
        for k, ax in enumerate(axes):
            w = f"{where}[{k}]"
            if not isinstance(ax, dict):
                raise PresetError(f"{w}: must be an object with 'input' or 'angle'")
            if ("input" in ax) == ("angle" in ax):
                raise PresetError(f"{w}: give exactly one of 'input' or 'angle'")
            if "input" in ax:
                self.index.append(integer(ax["input"], w + ".input", 0, dims - 1))
                self.cos.append(0)
                self.sin.append(0)
                self.is_angle.append(False)
            else:
                a = ax["angle"]
                if not (isinstance(a, list) and len(a) == 2):
                    raise PresetError(f"{w}.angle: {_show(a)} is not a [cos input, sin input] pair")
                self.cos.append(integer(a[0], w + ".angle[0]", 0, dims - 1))
                self.sin.append(integer(a[1], w + ".angle[1]", 0, dims - 1))
                self.index.append(0)
                self.is_angle.append(True)
        self.index, self.cos, self.sin = map(np.array, (self.index, self.cos, self.sin))
        self.is_angle = np.array(self.is_angle, dtype=bool)

    def values(self, obs):
        """The axes' values for one observation (float64)."""
        x = np.asarray(obs, dtype=np.float64).reshape(-1)
        out = x[self.index]
        if self.is_angle.any():
            out = np.where(self.is_angle, np.arctan2(x[self.sin], x[self.cos]), out)
        return out


@code("rbf")
class RbfGrid:
    """The normalized Gaussian grid of cac.RbfCode over the axes: `axes` a list of
    {"input": i, "centres": n, "range": [low, high] | "space"} (a line; "space" takes the
    observation space's bounds) or {"angle": [i_cos, i_sin], "centres": n} (a circle from 0 to
    2π, upright θ = 0 a centre)."""

    def __init__(self, spec, space, where):
        check_keys(spec, ["kind", "axes", "note"], where)
        dims = box_dims(space, "observation", where)
        axes = spec.get("axes")
        if not isinstance(axes, list) or not axes:
            raise PresetError(f"{where}.axes: must be a non-empty list of axes")
        self.inputs = Inputs(axes, dims, where + ".axes")
        centres, ranges, periodic = [], [], []
        for k, ax in enumerate(axes):
            w = f"{where}.axes[{k}]"
            check_keys(ax, ["input", "angle", "centres", "range"], w)
            centres.append(integer(ax.get("centres"), w + ".centres", 2, 1000))
            if "angle" in ax:
                if "range" in ax:
                    raise PresetError(f"{w}.range: an angle's axis is the circle (0, 2π)")
                ranges.append((0.0, 2.0 * math.pi))
                periodic.append(k)
            elif ax.get("range") == "space":
                ranges.append(space_range(space, ax["input"], w + ".range"))
            else:
                ranges.append(pair(ax.get("range"), w + ".range"))
        try:
            self.grid = _cac.RbfCode(centres, ranges, periodic=periodic)
        except ValueError as e:
            raise PresetError(f"{where}: {e}") from None
        self.units = self.grid.units

    def encode(self, obs):
        return self.grid.encode(self.inputs.values(obs))


@code("scaled")
class Scaled:
    """Each axis as (x − centre)/half-width: `axes` as the grid's, each with "scale": s (x/s),
    or "range": [low, high] | "space" (mapped onto [−1, 1]); an angle's axis is θ/scale."""

    def __init__(self, spec, space, where):
        check_keys(spec, ["kind", "axes", "note"], where)
        dims = box_dims(space, "observation", where)
        axes = spec.get("axes")
        if not isinstance(axes, list) or not axes:
            raise PresetError(f"{where}.axes: must be a non-empty list of axes")
        self.inputs = Inputs(axes, dims, where + ".axes")
        centre, half = [], []
        for k, ax in enumerate(axes):
            w = f"{where}.axes[{k}]"
            check_keys(ax, ["input", "angle", "scale", "range"], w)
            if ("scale" in ax) == ("range" in ax):
                raise PresetError(f"{w}: give exactly one of 'scale' or 'range'")
            if "scale" in ax:
                lo, hi = -number(ax["scale"], w + ".scale", positive=True), ax["scale"]
            elif ax["range"] == "space" and "input" in ax:
                lo, hi = space_range(space, ax["input"], w + ".range")
            else:
                lo, hi = pair(ax["range"], w + ".range")
            centre.append(0.5 * (lo + hi))
            half.append(0.5 * (hi - lo))
        self.centre, self.half = np.array(centre), np.array(half)
        self.units = len(axes)

    def encode(self, obs):
        return (self.inputs.values(obs) - self.centre) / self.half


@code("onehot")
class OneHot:
    """A Discrete observation as one unit per value."""

    def __init__(self, spec, space, where):
        check_keys(spec, ["kind", "note"], where)
        if type(space).__name__ != "Discrete":
            raise PresetError(f"{where}: the observation space {space} is not Discrete")
        self.start, self.units = int(space.start), int(space.n)

    def encode(self, obs):
        out = np.zeros(self.units)
        out[int(obs) - self.start] = 1.0
        return out


@action("continuous")
class Continuous:
    """The learner's a in [−1, 1]^k onto a Box: low + (a + 1)(high − low)/2, with "range":
    "space" (the Box's bounds) or [low, high] (the same for every component)."""

    def __init__(self, spec, space, where):
        check_keys(spec, ["kind", "range", "note"], where)
        self.action_dim = box_dims(space, "action", where)
        r = spec.get("range", "space")
        if r == "space":
            lo = np.asarray(space.low, dtype=np.float64)
            hi = np.asarray(space.high, dtype=np.float64)
            if not (np.isfinite(lo).all() and np.isfinite(hi).all() and (lo < hi).all()):
                raise PresetError(f"{where}.range: the action space {space} is not bounded; "
                                  "give [low, high]")
        else:
            lo, hi = (np.full(self.action_dim, v) for v in pair(r, where + ".range"))
        self.low, self.high, self.dtype = lo, hi, space.dtype

    def action(self, a):
        u = self.low + (np.asarray(a, dtype=np.float64) + 1.0) * 0.5 * (self.high - self.low)
        return np.clip(u, self.low, self.high).astype(self.dtype)


@action("discrete")
class DiscreteBins:
    """One learner output a in [−1, 1] split into equal bins, one per entry of "actions" (the
    Discrete action values in order along a; default every value in order)."""

    def __init__(self, spec, space, where):
        check_keys(spec, ["kind", "actions", "note"], where)
        if type(space).__name__ != "Discrete":
            raise PresetError(f"{where}: the action space {space} is not Discrete")
        start, n = int(space.start), int(space.n)
        values = spec.get("actions", list(range(start, start + n)))
        if not isinstance(values, list) or len(values) < 2:
            raise PresetError(f"{where}.actions: {_show(values)} is not a list of 2 or more actions")
        self.values = [integer(v, f"{where}.actions[{k}]", start, start + n - 1)
                       for k, v in enumerate(values)]
        self.action_dim = 1

    def action(self, a):
        k = int((float(a[0]) + 1.0) * 0.5 * len(self.values))
        return self.values[min(max(k, 0), len(self.values) - 1)]
