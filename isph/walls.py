"""Solids hold the water back: fluid particles are kept at least dr/4 outside every solid, the
tank's walls and each of the scene's solids alike; and the walls slip, as the pressure solve sees
them (`free_slip`).

Near the free surface wall and fluid particles both carry the surface pressure, and the pressure
alone does not stop a particle from crossing a wall (README, the numerical method)."""

from dataclasses import dataclass, field

import numpy as np

from isph import operators
from isph.jit import jit, pjit, prange

GAP = 0.25  # / dr: the least distance a fluid particle keeps from a face


@jit
def nearest_on_face(px, py, ax, ay, bx, by):
    """The nearest point (x, y) of the segment from (ax, ay) to (bx, by) to the point (px, py), and
    its distance."""
    dx, dy = bx - ax, by - ay
    t = min(max(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0), 1.0)
    nx, ny = ax + t * dx, ay + t * dy
    return nx, ny, np.sqrt((px - nx) ** 2 + (py - ny) ** 2)


@jit
def nearest_points(p, a, b):
    """For points p, (m, 2), and segments from a to b, (n, 2) each: the nearest point of each
    segment to each point, (m, n, 2), and its distance, (m, n)."""
    nearest, distance = np.empty((p.shape[0], a.shape[0], 2)), np.empty((p.shape[0], a.shape[0]))
    for i in range(p.shape[0]):
        for k in range(a.shape[0]):
            nearest[i, k, 0], nearest[i, k, 1], distance[i, k] = nearest_on_face(p[i, 0], p[i, 1], a[k, 0], a[k, 1],
                                                                                 b[k, 0], b[k, 1])
    return nearest, distance


@dataclass(frozen=True)
class Faces:
    """A solid's polygon as its faces, from corner a to corner b, with the outward normal and
    whether a particle found inside may leave by it: a face along the tank's own walls is no way
    out."""

    a: np.ndarray  # (n, 2)
    b: np.ndarray
    normal: np.ndarray
    exit: np.ndarray  # (n,) bool

    @classmethod
    def of(cls, solid, length):
        """The faces of ``solid`` (its anticlockwise `corners`) in a tank of ``length``."""
        a, b = solid.faces
        along = b - a
        normal = np.column_stack([along[:, 1], -along[:, 0]]) / np.hypot(*along.T)[:, None]
        on_tank = ((a[:, 0] == 0) & (b[:, 0] == 0)) | ((a[:, 0] == length) & (b[:, 0] == length)) | (
            (a[:, 1] == 0) & (b[:, 1] == 0))
        return cls(a, b, normal, ~on_tank)

    def hold(self, x, y, u, v, gap):
        """Move the particles inside or closer than ``gap`` to the solid to ``gap`` outside its
        nearest exit face (or corner), and remove their velocity into it; a mask of those held."""
        held = np.zeros(x.size, bool)
        hold_off_faces(x, y, u, v, self.a, self.b, self.normal, self.exit, gap, held)
        return held


@pjit
def hold_off_faces(x, y, u, v, a, b, normal, exit, gap, held):
    """`Faces.hold` over the faces from a to b: each point within the faces' bounding box (grown by
    ``gap``) is inside by the even-odd rule over all faces, or on its nearest exit face; one inside
    moves along that face's outward normal to ``gap`` off its nearest point, one nearer than ``gap``
    away from that point to ``gap`` off it; either loses its velocity into that direction."""
    lo_x, lo_y = a[:, 0].min() - gap, a[:, 1].min() - gap  # b's corners are a's: the faces close
    hi_x, hi_y = a[:, 0].max() + gap, a[:, 1].max() + gap
    for i in prange(x.size):
        px, py = x[i], y[i]
        if not (px > lo_x and px < hi_x and py > lo_y and py < hi_y):
            continue
        inside = False
        best, k_best, qx, qy = np.inf, -1, 0.0, 0.0
        for k in range(a.shape[0]):
            ax, ay, bx, by = a[k, 0], a[k, 1], b[k, 0], b[k, 1]
            if (ay > py) != (by > py) and px < ax + (py - ay) * (bx - ax) / (by - ay):
                inside = not inside
            if exit[k]:
                nx, ny, d = nearest_on_face(px, py, ax, ay, bx, by)
                if d < best:
                    best, k_best, qx, qy = d, k, nx, ny
        if k_best < 0:
            continue
        inside = inside or best == 0.0
        if not (inside or best < gap):
            continue
        if inside:
            ex, ey = normal[k_best, 0], normal[k_best, 1]
        else:
            ex, ey = (px - qx) / best, (py - qy) / best
        x[i] = qx + gap * ex
        y[i] = qy + gap * ey
        into = min(u[i] * ex + v[i] * ey, 0.0)
        u[i] -= into * ex
        v[i] -= into * ey
        held[i] = True


@dataclass
class WallContact:
    length: float  # the tank's walls are x = left, x = length and y = 0
    solids: list = field(default_factory=list)  # `Faces` of scene.solids
    left: float = 0.0  # the left wall's face: a paddle's where there is one
    held: int = 0  # fluid particles held back in the latest step (written to the output)

    @classmethod
    def of(cls, scene):
        return cls(scene.tank.length, [Faces.of(b, scene.tank.length) for b in scene.solids])


def move_left_wall(contact, x):
    """The tank's left wall with its face at x: a paddle's."""
    contact.left = x


def wall_contact(s):
    """Move each fluid particle closer than dr/4 to a solid, or inside it, to dr/4 outside the
    nearest face it may leave by, and remove its velocity into that face: the tank's walls (the
    side walls up to their top, tank.height) first, then the scene's solids."""
    P, nf, contact = s.particles, s.n_fluid, s.walls
    gap = GAP * s.scene.numerics.dr
    x, y, u, v = P.x[:nf], P.y[:nf], P.u[:nf], P.v[:nf]
    held = np.zeros(nf, bool)
    below_top = y < s.scene.tank.height  # the side walls end there: water above them may pass over
    for coordinate, speed, edge, outward, reach in ((x, u, contact.left + gap, 1, below_top),
                                                    (x, u, contact.length - gap, -1, below_top), (y, v, gap, 1, True)):
        j = np.flatnonzero((outward * coordinate < outward * edge) & reach)
        coordinate[j] = edge
        speed[j] = np.maximum(speed[j], 0.0) if outward > 0 else np.minimum(speed[j], 0.0)
        held[j] = True
    for faces in contact.solids:
        held |= faces.hold(x, y, u, v, gap)
    contact.held = int(np.count_nonzero(held))


@dataclass(frozen=True)
class FreeSlip:
    """The wall particles' unit normals into the water (`isph.particles.wall_normals`), in the
    order of the wall rows n_fluid..n_rows-1."""

    nx: np.ndarray
    ny: np.ndarray


def free_slip(s):
    """u* of the wall and dummy particles as the PPE's ∇·u* (11) sees it: the wall's own velocity
    plus its fluid neighbours' along the face, a wall that does not brake the water sliding over
    it (the no-slip of the viscous term reads the wall's own velocity, not this). At rest in the
    PPE, a wall under a film of water one or two particles deep gives ∇·u* ≠ 0 wherever the film's
    cover of its kernel changes along the face, and the pressure that answers it brakes the film
    (README, the numerical method)."""
    P, nf, nr, pairs = s.particles, s.n_fluid, s.n_rows, s.neighbours.pairs
    operators.add_free_slip(nf, nr, s.free_slip.nx, s.free_slip.ny, pairs.ptr, pairs.nbr, pairs.w, s.us, s.vs)
    s.us[nr:] = s.us[P.parent[nr:]]
    s.vs[nr:] = s.vs[P.parent[nr:]]
