"""The run's health: a step that leaves a non-finite value, a particle out of the tank (through a
wall or the bed, or over a wall's top) or inside a solid, or a speed above the bound, or a sample
whose water volume has moved beyond its bound, stops the run with a one-line message saying when,
where and why."""

from dataclasses import dataclass

import numpy as np

from isph.jit import jit


class Unstable(RuntimeError):
    """The run cannot go on; the message says when, where and why in one line."""


@dataclass
class Health:
    max_speed: float  # m/s: a faster fluid particle stops the run (numerics.max_speed)
    max_volume_change: float  # %: a larger change of the water's volume stops it (numerics.max_volume_change)
    start_volume: float = float("nan")  # the water's volume at the first sample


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


def volume_or_fail(s, volume):
    """Fail if the water's ``volume`` (the sampled water_volume) is further from the first sample's
    than the bound: the particles no longer hold the water incompressible. The run's densest or
    sparsest particle away from the surface, the furthest from its rest density, says where."""
    health = s.health
    if not np.isfinite(health.start_volume):
        health.start_volume = volume
        return
    change = 100.0 * (volume / health.start_volume - 1.0)
    if health.max_volume_change and abs(change) > health.max_volume_change:
        P, nf = s.particles, s.n_fluid
        off = np.where(s.surface[:nf], 0.0, np.abs(P.rho[:nf] / s.rest_density[:nf] - 1.0))
        i = int(np.argmax(off))
        raise Unstable(f"{_when(s)}: the water's volume has changed by {change:+.2f} % since the start, beyond the "
                       f"bound {health.max_volume_change:g} % (numerics.max_volume_change); furthest from its rest "
                       f"density, particle {i} at ({P.x[i]:.4f}, {P.y[i]:.4f}) m, ρ = {P.rho[i]:.1f} kg/m³")


def inside_or_fail(s, x, y, what, margin=0.0):
    """Fail if a fluid particle is not between the tank's walls and above its bed (the tank shrunk
    by ``margin``; < 0 widens it). The tank has no lid: water thrown above its walls' top
    (tank.height) falls back, unless it has passed over a wall, which the message says."""
    nf, L, H = s.n_fluid, s.scene.tank.length, s.scene.tank.height
    xf, yf = x[:nf], y[:nf]
    out = np.flatnonzero(~((xf > margin) & (xf < L - margin) & (yf > margin)))
    if out.size:
        i = out[0]
        where = f"({what} ({xf[i]:.4f}, {yf[i]:.4f}) m)"
        if yf[i] >= H:
            side = "left" if xf[i] <= margin else "right"
            raise Unstable(f"{_when(s)}: particle {i} spilled over the tank's {side} wall, above its top at "
                           f"tank.height = {H:g} m {where}")
        raise Unstable(f"{_when(s)}: particle {i} left the tank {where}")


def _when(s):
    return f"step {s.step}, t = {s.t:.4f} s"
