"""Solids hold the water back: fluid particles are kept at least dr/4 outside every solid, the
tank's walls and each of the scene's solid blocks alike.

Near the free surface wall and fluid particles both carry the surface pressure, and the pressure
alone does not stop a particle from crossing a wall (README, the numerical method)."""

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

EXITS = ("left", "right", "bottom", "top")


@dataclass(frozen=True)
class SolidBox:
    """A solid rectangle (unbounded for the tank's walls) and the faces a particle found in it may
    leave by: a face against the tank's own walls is no way out."""

    x0: float
    x1: float
    y0: float
    y1: float
    exits: tuple  # of EXITS


def solid_boxes(scene):
    """The tank's left, right and bottom walls, then ``scene.solids``."""
    L, inf = scene.tank.length, math.inf
    boxes = [SolidBox(-inf, 0.0, -inf, inf, ("right",)),  # left wall
             SolidBox(L, inf, -inf, inf, ("left",)),  # right wall
             SolidBox(-inf, inf, -inf, 0.0, ("top",))]  # bottom
    for b in scene.solids:
        exits = tuple(face for face, closed in zip(EXITS, (b.x0 <= 0, b.x1 >= L, b.y0 <= 0, False))
                      if not closed)
        boxes.append(SolidBox(b.x0, b.x1, b.y0, b.y1, exits))
    return boxes


@dataclass
class WallContact:
    boxes: list = field(default_factory=list)  # `solid_boxes` of the scene
    held: int = 0  # fluid particles held back in the latest step (written to the output)


def move_left_wall(contact, x):
    """The tank's left wall (the first of `solid_boxes`) with its face at x: a paddle's."""
    contact.boxes[0] = dataclasses.replace(contact.boxes[0], x1=x)


def wall_contact(s):
    """Move each fluid particle closer than dr/4 to a solid, or inside it, to dr/4 outside the
    nearest face it may leave by, and remove its velocity into that face."""
    P, nf = s.particles, s.n_fluid
    gap = 0.25 * s.scene.numerics.dr
    x, y, u, v = P.x[:nf], P.y[:nf], P.u[:nf], P.v[:nf]
    held = np.zeros(nf, bool)
    for box in s.walls.boxes:
        x0, x1, y0, y1 = box.x0 - gap, box.x1 + gap, box.y0 - gap, box.y1 + gap
        i = np.flatnonzero((x > x0) & (x < x1) & (y > y0) & (y < y1))
        if not i.size:
            continue
        depth = np.column_stack([x[i] - x0, x1 - x[i], y[i] - y0, y1 - y[i]])
        depth[:, [face not in box.exits for face in EXITS]] = np.inf
        face = np.argmin(depth, axis=1)
        for k, (coordinate, speed, edge, outward) in enumerate(((x, u, x0, -1), (x, u, x1, 1),
                                                                (y, v, y0, -1), (y, v, y1, 1))):
            j = i[face == k]
            coordinate[j] = edge
            speed[j] = np.maximum(speed[j], 0.0) if outward > 0 else np.minimum(speed[j], 0.0)
        held[i] = True
    s.walls.held = int(np.count_nonzero(held))
