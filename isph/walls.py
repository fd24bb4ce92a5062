"""The tank's walls hold the water back: fluid particles are kept at least dr/4 inside them.

Near the free surface wall and fluid particles both carry the surface pressure, and the pressure
alone does not stop a particle from crossing the wall (README, the numerical method)."""

from dataclasses import dataclass

import numpy as np


@dataclass
class WallContact:
    held: int = 0  # fluid particles held back in the latest step (written to the output)


def wall_contact(s):
    """Keep fluid particles at least dr/4 inside the tank walls x = 0, x = L, y = 0, removing the
    velocity into the wall."""
    P, nf, L = s.particles, s.n_fluid, s.scene.tank.length
    gap = 0.25 * s.scene.numerics.dr
    x, y, u, v = P.x[:nf], P.y[:nf], P.u[:nf], P.v[:nf]
    left, right, bottom = x < gap, x > L - gap, y < gap
    x[left], u[left] = gap, np.maximum(u[left], 0.0)
    x[right], u[right] = L - gap, np.minimum(u[right], 0.0)
    y[bottom], v[bottom] = gap, np.maximum(v[bottom], 0.0)
    s.walls.held = int(np.count_nonzero(left | right | bottom))
