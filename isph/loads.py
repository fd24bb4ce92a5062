"""The water's force on each of the scene's solids, per metre of width: the pressure on its faces,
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
class SolidLoads:
    index: list  # per solid, the wall particles nearest its wetted faces
    area: list  # per solid, A_i = ∫ n ds of each of them, (m, 2) (m per metre of width)
    lift: list  # per solid, B_i = ρ0 g (dr/2) ∫ n_y n ds of each of them, (m, 2) (N per metre)

    @classmethod
    def of(cls, scene, particles):
        walls = np.flatnonzero(particles.kind == WALL)
        nearest = cKDTree(np.column_stack([particles.x[walls], particles.y[walls]]))
        wetted = open_tank(scene).boundary
        dr, index, area, lift = scene.numerics.dr, [], [], []
        weight = scene.water.density * scene.water.gravity * 0.5 * dr
        for b in scene.solids:
            points, areas = _face_samples(shapely.intersection(wetted, b.shape.boundary), b.shape,
                                          dr / SAMPLES_PER_SPACING)
            owner = nearest.query(points)[1]
            A, B = np.zeros((walls.size, 2)), np.zeros((walls.size, 2))
            np.add.at(A, owner, areas)
            np.add.at(B, owner, weight * areas * (areas[:, 1] / np.hypot(*areas.T))[:, None])
            mine = np.flatnonzero(np.any(A != 0.0, axis=1))
            index.append(walls[mine])
            area.append(A[mine])
            lift.append(B[mine])
        return cls(index, area, lift)

    def forces(self, p, surface):
        """(number of solids, 2): each solid's (F_x, F_y) from the pressures ``p`` and the
        free-surface flags ``surface`` (N per metre)."""
        return np.array([-(~surface[i] @ (p[i, None] * a - b))
                         for i, a, b in zip(self.index, self.area, self.lift)]).reshape(-1, 2)


def solid_forces(s):
    """(number of solids, 2): each solid's (F_x, F_y) now (N per metre); NaN before the first step,
    whose pressure solve gives the wall particles their pressure."""
    if s.loads is None or s.step == 0:
        return np.full((len(s.scene.solids), 2), np.nan)
    return s.loads.forces(s.particles.p, s.surface)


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
