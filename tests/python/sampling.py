"""Random draws shared by the seeded tests."""

import math


def log_uniform(rng, low, high):
    return 10.0 ** rng.uniform(math.log10(low), math.log10(high))


def random_unit(rng):
    v = [rng.gauss(0.0, 1.0) for _ in range(3)]
    n = math.hypot(*v)
    return [x / n for x in v]


def sun_at(rng, c, cos_sin, norm):
    """`norm` (cos Φ ŝc + sin Φ û) for the unit axis `c` and a random unit û ⊥ ŝc; the caller
    passes (cos Φ, sin Φ), so angles near π can be drawn through π - Φ without losing digits."""
    v = random_unit(rng)
    along = sum(a * b for a, b in zip(v, c))
    u = [a - along * b for a, b in zip(v, c)]
    un = math.hypot(*u)
    return tuple(norm * (cos_sin[0] * ci + cos_sin[1] * ui / un) for ci, ui in zip(c, u))
