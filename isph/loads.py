"""The water's force on each of the scene's solids and on the tank's side walls (a paddle's
among them), per metre of width: the pressure on their faces,
F_k = −∮ p n ds, n the unit normal into the water, each stretch of face at the pressure of its
nearest wall particle carried the dr/2 from the particle to the face by the balance of normal
momentum at a fixed wall, ∂p/∂n = ρ0 g·n (the water's normal acceleration is zero there):
F_k = −Σ_i (p_i A_i − B_i) with A_i = ∫ n ds and B_i = ρ0 g (dr/2) ∫ n_y n ds over the face
nearest particle i, the sum over the wall particles that are not free surface (20), the dry ones
(a free-surface particle's pressure is the surface's, not the air's; so the face loses its last
stretch under the waterline, about ρ0 g dr²/2). The viscous shear is left out."""

from dataclasses import dataclass

import numpy as np
import shapely
from scipy.spatial import cKDTree

from isph.particles import WALL, open_tank

SAMPLES_PER_SPACING = 16  # points a spacing along a face, each given to its nearest wall particle


@dataclass
class FaceLoad:
    """A body's wetted faces as its wall particles stand for them: the particles nearest the faces,
    and A_i and B_i of each."""

    index: np.ndarray  # the wall particles
    area: np.ndarray  # A_i = ∫ n ds, (m, 2) (m per metre of width)
    lift: np.ndarray  # B_i = ρ0 g (dr/2) ∫ n_y n ds, (m, 2) (N per metre)

    @classmethod
    def on(cls, faces, body, walls, particles, scene):
        """The load of ``faces`` (lines on the boundary of the polygon ``body``) shared among the
        wall particles ``walls`` (indices), each stretch of face given to the nearest."""
        dr = scene.numerics.dr
        points, areas = _face_samples(faces, body, dr / SAMPLES_PER_SPACING)
        owner = cKDTree(np.column_stack([particles.x[walls], particles.y[walls]])).query(points)[1]
        weight = scene.water.density * scene.water.gravity * 0.5 * dr
        A, B = np.zeros((walls.size, 2)), np.zeros((walls.size, 2))
        np.add.at(A, owner, areas)
        np.add.at(B, owner, weight * areas * (areas[:, 1] / np.hypot(*areas.T))[:, None])
        mine = np.flatnonzero(np.any(A != 0.0, axis=1))
        return cls(walls[mine], A[mine], B[mine])

    def force(self, p, surface):
        """(F_x, F_y) from the pressures ``p`` and the free-surface flags ``surface`` (N per metre)."""
        i = self.index
        return -(~surface[i] @ (p[i, None] * self.area - self.lift))


@dataclass
class Loads:
    solids: list  # a FaceLoad per solid of the scene, its faces that the open tank's water can reach
    walls: tuple  # the tank's side walls' FaceLoads, left (the paddle's face, which its wall row
    # carries as it moves) and right, each over its wall row above the bed

    @classmethod
    def of(cls, scene, particles):
        P, L, top = particles, scene.tank.length, scene.tank.height
        walls = np.flatnonzero(P.kind == WALL)
        wetted = open_tank(scene).boundary
        solids = [FaceLoad.on(shapely.intersection(wetted, b.shape.boundary), b.shape, walls, P, scene)
                  for b in scene.solids]
        sides = []
        for x, behind, row in ((0.0, shapely.box(-1.0, 0.0, 0.0, top), P.x[walls] < 0.0),
                               (L, shapely.box(L, 0.0, L + 1.0, top), P.x[walls] > L)):
            face = shapely.intersection(wetted, shapely.LineString([(x, 0.0), (x, top)]))
            sides.append(FaceLoad.on(face, behind, walls[row & (P.y[walls] > 0.0)], P, scene))
        return cls(solids, tuple(sides))

    def forces(self, p, surface):
        """(number of solids, 2): each solid's (F_x, F_y) (N per metre)."""
        return np.array([load.force(p, surface) for load in self.solids]).reshape(-1, 2)

    def pushes(self, p, surface):
        """(2,): the water's push on the left and the right wall, outwards, −F_x and F_x (N per
        metre): on a vertical face B_i = 0, and a moving paddle's own acceleration, whose part of
        the carry is ρ0 a dr/2 along the wetted height, is left out (its size: README, Using it,
        the paddle)."""
        left, right = (load.force(p, surface)[0] for load in self.walls)
        return np.array([-left, right])


def solid_forces(s):
    """(number of solids, 2): each solid's (F_x, F_y) now (N per metre); NaN before the first step,
    whose pressure solve gives the wall particles their pressure."""
    if s.step == 0:
        return np.full((len(s.scene.solids), 2), np.nan)
    return s.loads.forces(s.particles.p, s.surface)


def wall_pushes(s):
    """(2,): the water's push on the tank's left and right walls now (N per metre); NaN before the
    first step, as `solid_forces`."""
    if s.step == 0:
        return np.full(2, np.nan)
    return s.loads.pushes(s.particles.p, s.surface)


def _face_samples(faces, solid, step):
    """Points about ``step`` apart along the lines of ``faces`` (on the boundary of ``solid``), each
    with n ds, its stretch of face times the normal pointing out of the solid."""
    points, areas = [np.empty((0, 2))], [np.empty((0, 2))]
    for line in shapely.get_parts(faces):
        coords = shapely.get_coordinates(line)
        for a, b in zip(coords[:-1], coords[1:]):
            length = float(np.hypot(*(b - a)))
            n = max(1, int(np.ceil(length / step)))
            normal = np.array([b[1] - a[1], a[0] - b[0]]) / length
            middle = 0.5 * (a + b)
            if shapely.contains_xy(solid, *(middle + 1e-6 * length * normal)):
                normal = -normal
            points.append(a + np.outer((np.arange(n) + 0.5) / n, b - a))
            areas.append(np.tile(normal * length / n, (n, 1)))
    return np.concatenate(points), np.concatenate(areas)
