"""Student-t quantiles, for intervals mean ± t sem with the replicas' M − 1
degrees of freedom (scipy is not a dependency of the report).

The CDF is the integral of the t density from 0, by Simpson's rule on a fine
grid in u = arctan(x) (the density has heavy tails for few degrees of freedom,
which the substitution makes bounded); the quantile is found by bisection.
Accurate to better than 1e-6 for dof >= 1 (checked in tests/test_student_t.py
against the tabulated 12.706, 4.303, 2.776, 2.042)."""
import math

import numpy as np

_GRID = 4001  # odd: Simpson's rule


def _density_in_u(u, dof):
    """t density times dx/du at x = tan(u)."""
    x = np.tan(u)
    log_c = math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2) - 0.5 * math.log(dof * math.pi)
    return np.exp(log_c - (dof + 1) / 2 * np.log1p(x * x / dof)) * (1 + x * x)


def _cdf_above_half(x, dof):
    """P(T <= x) for x >= 0."""
    u = np.linspace(0.0, math.atan(x), _GRID)
    f = _density_in_u(u, dof)
    h = u[1] - u[0]
    return 0.5 + h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum())


def t_cdf(x, dof):
    """P(T <= x) with `dof` degrees of freedom (the normal CDF for dof = inf)."""
    if dof is None or not math.isfinite(dof):
        return 0.5 * math.erfc(-x / math.sqrt(2))
    if dof < 1:
        raise ValueError("t_cdf: dof = %r < 1" % dof)
    return float(_cdf_above_half(x, dof)) if x >= 0 else 1.0 - float(_cdf_above_half(-x, dof))


def t_quantile(p, dof):
    """x with P(T <= x) = p for 0.5 <= p < 1; the normal quantile for dof = inf."""
    if not 0.5 <= p < 1:
        raise ValueError("t_quantile: p = %r outside [0.5, 1)" % p)
    if dof is None or not math.isfinite(dof):
        return normal_quantile(p)
    if dof < 1:
        raise ValueError("t_quantile: dof = %r < 1" % dof)
    lo, hi = 0.0, 1.0
    while _cdf_above_half(hi, dof) < p:
        hi *= 2.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _cdf_above_half(mid, dof) < p else (lo, mid)
    return 0.5 * (lo + hi)


def normal_quantile(p):
    """Phi^-1(p) by bisection on erf (p in (0, 1))."""
    lo, hi = -40.0, 40.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if 0.5 * math.erfc(-mid / math.sqrt(2)) < p else (lo, mid)
    return 0.5 * (lo + hi)


def two_sided(confidence, dof):
    """The factor t of a two-sided `confidence` interval mean ± t sem."""
    return t_quantile(0.5 + confidence / 2, dof)
