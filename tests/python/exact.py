"""The memo's equations in 50-digit arithmetic (mpmath) on the exact double inputs.

Φ is the geometric angle between s and ŝc, atan2(|s × ŝc|, s · ŝc), which is what eq. (2)'s
acos(s · ŝc / |s|) means for a unit ŝc; evaluated in 50 digits, either form is exact to far
below a double's rounding, and this one also holds for the held ŝc, which is unit only to
the last bit. mpmath's exponent range is unbounded, so no magnitude over- or underflows.
"""

import math

import mpmath

DIGITS = 50


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _norm(a):
    return mpmath.sqrt(_dot(a, a))


def _exact(v):
    # mpf of a Python float is exact: the double's binary value, unrounded.
    return tuple(mpmath.mpf(x) for x in v)


def eigen_axis_180(sHatBdyCmd):
    """Memo eqs. (8)-(9) for the held commanded axis."""
    c = _exact(sHatBdyCmd)
    e = _cross(c, (1, 0, 0))
    if _norm(e) < mpmath.mpf("0.1"):
        e = _cross(c, (0, 1, 0))
    n = _norm(e)
    return tuple(x / n for x in e)


def memo_guidance(s, sHatBdyCmd, smallAngle=0.0, minUnitMag=0.0):
    """σ_B/R and Φ by the memo (§1.2) for sun heading `s` and the held axis `sHatBdyCmd`,
    with its branches: (None, None) without a sun heading (|s| <= minUnitMag); σ = 0 within
    smallAngle of ŝc; σ along ê180 within smallAngle of -ŝc or at exact opposition, where
    eq. (1) has no axis. Returns mpf values."""
    with mpmath.workdps(DIGITS):
        sv, c = _exact(s), _exact(sHatBdyCmd)
        n = _norm(sv)
        if not n > mpmath.mpf(minUnitMag):
            return None, None
        cross = _cross(sv, c)
        w = _norm(cross)
        phi = mpmath.atan2(w, _dot(sv, c))  # eq. (2), the geometric angle
        if phi < smallAngle or (w == 0 and phi == 0):
            return (mpmath.mpf(0),) * 3, phi
        if mpmath.pi - phi < smallAngle or w == 0:
            axis = eigen_axis_180(sHatBdyCmd)  # §1.2.3, eqs. (8)-(9)
        else:
            axis = tuple(x / w for x in cross)  # eq. (1)
        t = mpmath.tan(phi / 4)  # eq. (3)
        return tuple(t * x for x in axis), phi


def spin_rate(s, sunAxisSpinRate):
    """Eq. (4): ω_R/N = ŝ θ̇, about the unit sun heading."""
    with mpmath.workdps(DIGITS):
        sv = _exact(s)
        n = _norm(sv)
        return tuple(x / n * mpmath.mpf(sunAxisSpinRate) for x in sv)


def abs_error(value, exact):
    """|value - exact| as a float; infinite for a non-finite value."""
    if not math.isfinite(value):
        return math.inf
    with mpmath.workdps(DIGITS):
        return float(abs(mpmath.mpf(value) - exact))


def vector_error(values, exact):
    """The largest absolute component error."""
    return max(abs_error(v, e) for v, e in zip(values, exact))
