#!/usr/bin/python3
"""The coefficients of sim/fast_cartpole.h's sine and cosine: polynomials minimax in the relative
error on |r| <= pi/4 (Remez's exchange algorithm in 60-digit decimal arithmetic), printed as C++
hexadecimal literals with the error they reach before rounding.

    scripts/minimax_sincos.py sin 6     # sin r = r + r z S(z), S with 6 coefficients (z = r^2)
    scripts/minimax_sincos.py cos 7     # cos r = 1 + z C(z), C with 7 coefficients

The rounded coefficients' bound against libm is what tests/sim/fast_cartpole_test.cpp proves
over dense grids and at every quadrant boundary; this only finds them.
"""

import math
import sys
from decimal import Decimal, getcontext

getcontext().prec = 60
PI = Decimal("3.14159265358979323846264338327950288419716939937510582097494459")


def series(x, first, start):
    """sin (first x, start 1) or cos (first 1, start 0) by their series, to 1e-70."""
    total, term, k = Decimal(0), first, start
    while abs(term) > Decimal(10) ** -70:
        total += term
        term = -term * x * x / ((k + 1) * (k + 2))
        k += 2
    return total


def target(kind, z):
    """(F, w): the polynomial part to fit and the value it is relative to."""
    r = z.sqrt()
    if kind == "sin":
        f = series(r, r, 1) / r if z else Decimal(1)
        return f - 1, f  # sin r / r = 1 + z S(z)
    c = series(r, Decimal(1), 0)
    return c - 1, c  # cos r = 1 + z C(z)


def error(kind, coef, z):
    f, w = target(kind, z)
    return (sum(c * z ** (j + 1) for j, c in enumerate(coef)) - f) / w


def solve(a, b):
    n = len(b)
    m = [row[:] + [v] for row, v in zip(a, b)]
    for i in range(n):
        p = max(range(i, n), key=lambda k: abs(m[k][i]))
        m[i], m[p] = m[p], m[i]
        for k in range(i + 1, n):
            f = m[k][i] / m[i][i]
            for j in range(i, n + 1):
                m[k][j] -= f * m[i][j]
    x = [Decimal(0)] * n
    for i in reversed(range(n)):
        x[i] = (m[i][n] - sum(m[i][j] * x[j] for j in range(i + 1, n))) / m[i][i]
    return x


def remez(kind, n, top, rounds=12, grid=2000):
    """n coefficients of z^1 .. z^n on [0, top]; returns them and the largest error."""
    points = [top * Decimal((1 - math.cos(math.pi * (i + 0.5) / (n + 1))) / 2)
              for i in range(n + 1)]
    points[-1] = top
    zs = [top * Decimal(i) / grid for i in range(1, grid + 1)]
    for _ in range(rounds):
        rows, rhs = [], []
        for i, z in enumerate(points):
            f, w = target(kind, z)
            rows.append([z ** (j + 1) / w for j in range(n)] + [Decimal((-1) ** i)])
            rhs.append(f / w)
        coef = solve(rows, rhs)[:n]
        errs = [error(kind, coef, z) for z in zs]
        # The local extremes of the error, neighbours of one sign merged, n + 1 of them kept.
        ext = [zs[i] for i in range(grid)
               if (i == 0 or abs(errs[i]) >= abs(errs[i - 1]))
               and (i + 1 == grid or abs(errs[i]) >= abs(errs[i + 1]))]
        merged = []
        for z in ext:
            e = error(kind, coef, z)
            if merged and (error(kind, coef, merged[-1]) > 0) == (e > 0):
                if abs(e) > abs(error(kind, coef, merged[-1])):
                    merged[-1] = z
            else:
                merged.append(z)
        while len(merged) > n + 1:
            first, last = (abs(error(kind, coef, merged[k])) for k in (0, -1))
            merged.pop(0 if first < last else -1)
        if len(merged) == n + 1:
            points = merged
    return coef, max(abs(e) for e in errs)


def main():
    args = sys.argv[1:]
    if len(args) != 2 or args[0] not in ("sin", "cos") or args[1] not in map(str, range(1, 13)):
        print("usage: minimax_sincos.py sin|cos COEFFICIENTS (1 to 12)", file=sys.stderr)
        return 2
    kind, n = args[0], int(args[1])
    coef, worst = remez(kind, n, (PI / 4) ** 2)
    print(f"{kind}, {n} coefficients: relative error {float(worst):.3g} "
          f"(2^{math.log2(float(worst)):.1f}) before rounding")
    for c in coef:
        print(float(c).hex())
    return 0


if __name__ == "__main__":
    sys.exit(main())
