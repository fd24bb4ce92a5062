"""The run's health: a step that leaves a non-finite value, a particle out of the tank or inside a
solid, or a speed above the bound stops the run with a one-line message saying when, where and
why."""

from dataclasses import dataclass

import numpy as np

from isph.jit import jit


class Unstable(RuntimeError):
    """The run cannot go on; the message says when, where and why in one line."""


@dataclass
class Health:
    max_speed: float  # m/s: a faster fluid particle stops the run (numerics.max_speed)


def health_check(s):
    """Stop at the first NaN, speed above the bound, particle outside the tank or inside one of the
    scene's solids (named by its index)."""
    P, nf = s.particles, s.n_fluid
    bad, i = _first_unwell(P.u[:nf], P.v[:nf], P.p[:nf], s.health.max_speed)
    if bad >= 0:
        raise Unstable(f"{_when(s)}: particle {bad} at ({P.x[bad]:.4f}, {P.y[bad]:.4f}) m has a "
                       "non-finite velocity or pressure")
    if i >= 0:
        bound, speed = s.health.max_speed, np.hypot(P.u[i], P.v[i])
        raise Unstable(f"{_when(s)}: particle {i} at ({P.x[i]:.4f}, {P.y[i]:.4f}) m moves at {speed:.3g} m/s, "
                       f"above the bound {bound:.3g} m/s")
    inside_or_fail(s, P.x, P.y, "position")
    x, y = P.x[:nf], P.y[:nf]
    for k, b in enumerate(s.scene.solids):
        inside = np.flatnonzero(b.contains(x, y))
        if inside.size:
            i = inside[0]
            raise Unstable(f"{_when(s)}: particle {i} at ({x[i]:.4f}, {y[i]:.4f}) m is inside solids[{k}]")


@jit
def _first_unwell(u, v, p, bound):
    """The first particle with a non-finite velocity or pressure, and the fastest above ``bound``
    (the first of the fastest); −1 where none: one pass, not NumPy's temporaries every step."""
    bad, fast, fastest = -1, -1, bound
    for i in range(u.size):
        speed = np.hypot(u[i], v[i])
        if not (np.isfinite(speed) and np.isfinite(p[i])):
            if bad < 0:
                bad = i
        elif speed > fastest:
            fast, fastest = i, speed
    return bad, fast


def inside_or_fail(s, x, y, what, margin=0.0):
    """Fail if a fluid particle is not inside the tank (shrunk by ``margin``; < 0 widens it)."""
    nf, L, H = s.n_fluid, s.scene.tank.length, s.scene.tank.height
    xf, yf = x[:nf], y[:nf]
    out = np.flatnonzero(~((xf > margin) & (xf < L - margin) & (yf > margin) & (yf < H - margin)))
    if out.size:
        i = out[0]
        raise Unstable(f"{_when(s)}: particle {i} left the tank ({what} ({xf[i]:.4f}, {yf[i]:.4f}) m)")


def _when(s):
    return f"step {s.step}, t = {s.t:.4f} s"
