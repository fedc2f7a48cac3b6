# The interval and tests shared by this folder's scripts (pairs.py, pool.py).
import math


def wilson(k, n, z=1.959963984540054):
    """The Wilson 95% interval of k successes in n, as "[lo, hi]"."""
    p = k / n
    d = 1 + z * z / n
    c = p + z * z / (2 * n)
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return f"[{(c - h) / d:.2f}, {(c + h) / d:.2f}]"


def mcnemar(b, c):
    """Exact two-sided McNemar: the discordant pairs as Binomial(b + c, 1/2)."""
    n = b + c
    k = min(b, c)
    return min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n) if n else 1.0


def fisher(a, n1, b, n2):
    """Two-sided Fisher exact test of a/n1 against b/n2: the tables as likely or less."""
    k, n = a + b, n1 + n2

    def p(x):
        return math.comb(n1, x) * math.comb(n2, k - x) / math.comb(n, k)

    p0 = p(a)
    return min(1.0, sum(p(x) for x in range(max(0, k - n2), min(k, n1) + 1)
                        if p(x) <= p0 * (1 + 1e-9)))
