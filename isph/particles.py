"""Particles as a structure of flat arrays, and their construction from a scene.

Particles sit on a square lattice of spacing dr, each at the centre of the dr × dr cell it
stands for; in a porous block whose pores hold the water the lattice is 1/√n wider
(`isph.porous`). Fluid particles fill the water; solid cells (outside the tank and inside solid
blocks) within three cells of the water become boundary particles: the first layer are wall
particles, the next two dummy particles (the paper's one row of walls and two of dummies).
Particles are stored fluid first, then wall, then dummy, and none is created or destroyed.
"""

from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from isph.kernels import kernel_value
from isph.theory import SOLITARY_THEORIES, grimshaw_velocity

FLUID, WALL, DUMMY = 0, 1, 2
KIND_NAMES = {FLUID: "fluid", WALL: "wall", DUMMY: "dummy"}


@dataclass
class Particles:
    """Flat arrays of length N, SI units; ``kind`` is FLUID, WALL or DUMMY."""

    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray
    p: np.ndarray
    rho: np.ndarray
    m: np.ndarray
    kind: np.ndarray
    parent: np.ndarray  # for a dummy, the wall particle whose pressure it mirrors; -1 otherwise

    @property
    def n(self):
        return self.x.size

    @property
    def n_fluid(self):
        return int(np.count_nonzero(self.kind == FLUID))

    @property
    def n_boundary_rows(self):
        """Particles that carry an unknown pressure: fluid and wall (they come first)."""
        return int(np.count_nonzero(self.kind != DUMMY))


def _lattice(scene):
    dr, L, H = scene.numerics.dr, scene.tank.length, scene.tank.height
    nx, ny = int(round(L / dr)), int(round(H / dr))
    ix = np.arange(-3, nx + 3)
    iy = np.arange(-3, ny + 1)
    X, Y = np.meshgrid((ix + 0.5) * dr, (iy + 0.5) * dr, indexing="ij")
    return X, Y


def _solid_layers(scene, X, Y):
    """Chessboard distance of each solid cell to the nearest open cell (0 for open cells)."""
    L, H = scene.tank.length, scene.tank.height
    solid = ((X < 0) | (X > L) | (Y < 0)) & (Y < H)
    for b in scene.solids:
        solid |= b.contains(X, Y)
    return ndimage.distance_transform_cdt(solid, metric="chessboard")


def _wave_elevation(scene, X):
    """η of the initial condition: the solitary wave of ``initial.theory``, else 0."""
    s = scene
    if s.initial.kind == "solitary":
        elevation, _ = SOLITARY_THEORIES[s.initial.theory]
        return elevation(X, 0.0, s.initial.amplitude, s.wave_depth, s.initial.crest_x, s.water.gravity)
    return np.zeros_like(X)


def _wet(scene, X, Y, eta):
    """Points under the water: below the still level and the wave's elevation ``eta`` at X, or in
    a water block."""
    water = Y < scene.water.level + eta
    for b in scene.water_blocks:
        water |= b.contains(X, Y)
    return water


def _water(scene, X, Y, layers):
    s = scene
    inside = (layers == 0) & (X > 0) & (X < s.tank.length) & (Y > 0) & (Y < s.tank.height)
    for b in s.porous:
        if b.holds_water:  # filled by `_pore_water` instead
            inside &= ~b.contains(X, Y)
    eta = _wave_elevation(s, X)
    under_wave = Y < s.water.level + eta
    return _wet(s, X, Y, eta) & inside, under_wave, eta


def _pore_water(scene):
    """The water in the blocks whose pores hold it: each particle stands for dr² of water and
    dr²/n of block, on a lattice of columns (x1 − x0)/round((x1 − x0)√n/dr) apart and rows
    dr²/(n × that) apart from the block's lower-left corner, where the cell centre is wet and
    outside every solid."""
    dr, xs, ys = scene.numerics.dr, [], []
    for b in scene.porous:
        if not b.holds_water:
            continue
        columns = max(1, round((b.x1 - b.x0) * np.sqrt(b.porosity) / dr))
        sx = (b.x1 - b.x0) / columns
        sy = dr * dr / (b.porosity * sx)
        X, Y = np.meshgrid(b.x0 + (np.arange(columns) + 0.5) * sx,
                           b.y0 + (np.arange(int((b.y1 - b.y0) / sy)) + 0.5) * sy, indexing="ij")
        keep = _wet(scene, X, Y, _wave_elevation(scene, X))
        for solid in scene.solids:
            keep &= ~solid.contains(X, Y)
        xs.append(X[keep])
        ys.append(Y[keep])
    return np.concatenate(xs) if xs else np.zeros(0), np.concatenate(ys) if ys else np.zeros(0)


def _initial_velocity(scene, X, Y, eta):
    """(u, v) of the wave: (26) u = η √(g/d) or the Boussinesq-consistent u = c η/(d + η), v = 0,
    for the paper's wave; the third-order wave's own (u, v) (`isph.theory.grimshaw_velocity`)."""
    g, d, a = scene.water.gravity, scene.wave_depth, scene.initial.amplitude
    if scene.initial.kind != "solitary":
        return np.zeros_like(eta), np.zeros_like(eta)
    if scene.initial.theory == "grimshaw":
        return grimshaw_velocity(X, Y - (scene.water.level - d), 0.0, a, d, scene.initial.crest_x, g)
    if scene.initial.velocity == "paper":
        return eta * np.sqrt(g / d), np.zeros_like(eta)
    return np.sqrt(g * (d + a)) * eta / (d + eta), np.zeros_like(eta)


def lattice_mass(rho0, dr, h, kernel):
    """(4) m = ρ0 / Σ_j W_ij, the sum taken over the full initial lattice around a particle.

    Every particle gets this mass: taking (4) over each particle's own neighbours would make the
    free-surface particles (half their neighbours missing) heavier, and the rows under them denser
    than ρ0 at rest, which the pressure solve would then push apart.
    """
    reach = int(np.ceil(2 * h / dr))
    k = np.arange(-reach, reach + 1) * dr
    r = np.hypot(*np.meshgrid(k, k))
    return rho0 / sum(kernel_value(kernel, float(rij), h) for rij in r.ravel())


def build_particles(scene, h, kernel):
    """Lay out the particles of ``scene``, with the mass (4) and hydrostatic pressure."""
    X, Y = _lattice(scene)
    layers = _solid_layers(scene, X, Y)
    water, under_wave, eta = _water(scene, X, Y, layers)
    in_porous = np.zeros_like(water)
    for b in scene.porous:
        in_porous |= b.contains(X, Y)
    moving = under_wave & ~in_porous  # the wave's velocity; zero in porous blocks
    u0, v0 = (np.where(moving, c, 0.0) for c in _initial_velocity(scene, X, Y, eta))
    x_pores, y_pores = _pore_water(scene)
    boundary = [((layers == 1), WALL), ((layers == 2) | (layers == 3), DUMMY)]
    x = np.concatenate([X[water], x_pores] + [X[mask] for mask, _ in boundary])
    y = np.concatenate([Y[water], y_pores] + [Y[mask] for mask, _ in boundary])
    kind = np.concatenate([np.full(np.count_nonzero(water) + x_pores.size, FLUID, np.int8)]
                          + [np.full(np.count_nonzero(mask), k, np.int8) for mask, k in boundary])
    still = np.zeros(x_pores.size + np.count_nonzero(kind != FLUID))
    u = np.concatenate([u0[water], still])
    v = np.concatenate([v0[water], still])
    parent = np.full(x.size, -1, np.int64)
    walls = np.flatnonzero(kind == WALL)
    dummies = np.flatnonzero(kind == DUMMY)
    if dummies.size:
        _, nearest = cKDTree(np.column_stack([x[walls], y[walls]])).query(
            np.column_stack([x[dummies], y[dummies]]))
        parent[dummies] = walls[nearest]
    rho0, g = scene.water.density, scene.water.gravity
    m = np.full(x.size, lattice_mass(rho0, scene.numerics.dr, h, kernel))
    p = np.where(kind == FLUID, rho0 * g * np.maximum(scene.water.level - y, 0.0), 0.0)
    return Particles(x=x, y=y, u=u, v=v, p=p, rho=np.full_like(x, rho0), m=m,
                     kind=kind, parent=parent)
