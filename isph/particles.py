"""Particles as a structure of flat arrays, and their construction from a scene.

Fluid particles sit on a square lattice of spacing dr, each at the centre of the dr × dr cell it
stands for; each column is stretched so that its top cell ends at the surface and, over a sloping
bed, its lowest starts on the bed; in a porous block whose pores hold the water the lattice is
1/√n wider (`isph.porous`). The boundary
particles lie in rows along the faces of the solids (the tank's walls and the scene's solids),
dr apart along each face and (k + ½) dr behind it: the first row are wall particles, the next
two dummy particles (the paper's one row of walls and two of dummies). Behind a face along the
lattice's lines the rows fall on the lattice's cell centres, where the fluid's neighbours are.
Particles are stored fluid first, then wall, then dummy, and none is created or destroyed.
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import shapely
from scipy.spatial import cKDTree

from isph.kernels import KERNELS, kernel_value
from isph.porous import height_in_pores, pore_height
from isph.walls import GAP, nearest_points
from isph.theory import SOLITARY_THEORIES, SOLITARY_VELOCITIES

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


BOUNDARY_ROWS = 3  # one row of wall particles, two of dummies (the paper's)


def open_tank(scene):
    """The tank's inside and the air above its walls' tops, less the solids, as a shapely polygon:
    the walls are BOUNDARY_ROWS spacings thick, and their rows stop at the top, under the air."""
    dr, L, H = scene.numerics.dr, scene.tank.length, scene.tank.height
    reach = (BOUNDARY_ROWS + 1) * dr
    tank = shapely.union(shapely.box(0.0, 0.0, L, H), shapely.box(-reach, H, L + reach, H + reach))
    return tank.difference(shapely.union_all([b.shape for b in scene.solids])) if scene.solids else tank


def _along(a, b, dr):
    """a, then points about dr apart towards b (b is the next face's first): on a face along the
    lattice's lines the lattice's cell centres at least dr/2 from both ends, in line with the
    water's lattice; on any other face n − 1 points evenly between, n its length in whole spacings."""
    for axis in (0, 1):
        if a[1 - axis] == b[1 - axis]:
            lo, hi = sorted((a[axis], b[axis]))
            centres = (np.arange(np.ceil(lo / dr - 1e-9), np.floor(hi / dr - 1 + 1e-9) + 1) + 0.5) * dr
            points = np.empty((centres.size + 1, 2))
            points[0] = a
            points[1:, axis] = centres if a[axis] == lo else centres[::-1]
            points[1:, 1 - axis] = a[1 - axis]
            return points
    n = max(1, round(float(np.hypot(*(b - a))) / dr))
    return a + np.outer(np.arange(n) / n, b - a)


def _boundary_rows(scene):
    """(x, y, row, share) of the boundary particles: points about dr apart on the curves
    (row + ½) dr outside the open tank's faces, row < BOUNDARY_ROWS, up to the tank's top, mitred
    at the corners as the lattice's cells are: rows parallel to each face, which behind a face
    along the lattice's lines are its cell centres. Two points closer than 3dr/4 (where two faces'
    rows meet) become one, halfway; a point within round-off of a cell centre is put on it. Each
    point's share of its row (`_row_share`) weighs its mass."""
    dr, L, H = scene.numerics.dr, scene.tank.length, scene.tank.height
    domain, points, rows, curves = open_tank(scene), [], [], []
    for row in range(BOUNDARY_ROWS):
        grown = domain.buffer((row + 0.5) * dr, join_style="mitre", mitre_limit=10.0)
        for ring in shapely.get_rings(shapely.get_parts(grown)):
            corners = shapely.get_coordinates(ring)
            along = np.concatenate([_along(a, b, dr) for a, b in zip(corners[:-1], corners[1:])])
            points.append(along)
            rows.append(np.full(len(along), row))
            curves.append(np.full(len(along), len(curves)))
    xy, row, curve = np.concatenate(points), np.concatenate(rows), np.concatenate(curves)
    cell = (np.round(xy / dr - 0.5) + 0.5) * dr
    xy = np.where(np.abs(xy - cell) < 1e-6 * dr, cell, xy)
    keep = (xy[:, 1] < H) & (np.abs(xy[:, 0] - 0.5 * L) < 0.5 * L + BOUNDARY_ROWS * dr)
    for i, j in sorted(cKDTree(xy).query_pairs(0.75 * dr)):  # where two faces' rows meet
        if keep[i] and keep[j]:
            xy[i], keep[j] = 0.5 * (xy[i] + xy[j]), False
    xy, row, curve = xy[keep], row[keep], curve[keep]
    return xy[:, 0], xy[:, 1], row, _row_share(xy, curve, dr)


def _row_share(xy, curve, dr):
    """Each point's share of its row's length in spacings: half the way to each of its
    neighbours along the curve, over dr (1 within round-off is 1, so that a row on the lattice's
    cells weighs as the lattice does). A gap of 2 dr or more is where the row leaves the tank's
    top; a point beside one takes its other spacing alone. Where the rows of a slope and a flat
    bed meet the merged points stand 1.25 dr apart: weighed as dr, the wall there was too light,
    and still water over the toe moved at 25 mm/s (README, the numerical method)."""
    share = np.ones(len(xy))
    for c in np.unique(curve):
        k = np.flatnonzero(curve == c)
        gap = np.hypot(*(np.roll(xy[k], -1, axis=0) - xy[k]).T) / dr  # to the next point, cyclic
        pair = np.column_stack([np.roll(gap, 1), gap])  # to the point before and after
        near = pair < 2.0
        share[k] = np.where(near.any(axis=1), np.sum(pair * near, axis=1) / np.maximum(near.sum(axis=1), 1), 1.0)
    return np.where(np.abs(share - 1.0) < 1e-6, 1.0, share)


def _water_points(scene):
    """(x, y) of the water's particles outside the blocks whose pores hold it, ordered by x, then
    y, and each one's stretch (its cell's height over dr): the lattice's cell centres in the open
    tank under the wave's surface or in a water block, each column that reaches the surface laid
    from its bed to it (`_stretch_columns`)."""
    s, dr, L, H = scene, scene.numerics.dr, scene.tank.length, scene.tank.height
    X, Y = np.meshgrid((np.arange(round(L / dr)) + 0.5) * dr, (np.arange(round(H / dr)) + 0.5) * dr, indexing="ij")
    eta, tank = _wave_elevation(s, X), open_tank(s)
    water = shapely.contains_xy(tank, X, Y) & _wet(s, X, Y, eta)
    for b in s.porous:
        if b.holds_water:  # filled by `_pore_water` instead
            water &= ~b.contains(X, Y)
    Y, stretch = _stretch_columns(water, X, Y, s.water.level + eta[:, 0], dr, tank.boundary)
    return X[water], Y[water], stretch[water]


def _stretch_columns(water, X, Y, surface, dr, faces):
    """The lattice's columns (its rows ``dr`` apart: the water's lattice, or a pore lattice's
    rows, `_pore_water`) spaced evenly from their bed to the ``surface`` above them, so that
    the top cell ends at the surface and the lowest starts on the bed: the topmost run of wet cells
    of a column, from the face under its lowest cell's centre, which lies within dr of it (the next
    centre down is in the solid), or from that cell's lower edge where no face is there (in a water
    block) or the first particle would stand nearer a face than the walls allow (a steep face). The cells whose centres are under the surface and above the
    bed are as many as whole spacings fit between them, so a run keeps its particles and stretches
    by a factor within 1 ± 1/(2n): the wave's crest and volume are the theory's whatever a/dr is (a
    lattice cut at the surface loses up to dr/2 of the crest: the convergence page), and the water
    over a sloping bed starts on it (the lattice leaves it 0 to dr above it: the run-up page). A
    column whose top cell does not end within dr/2 of the surface (under a solid, or a water block
    above it) is left as it is. Returns the new Y and each point's factor, by which its mass and
    volume scale."""
    Y, stretch = Y.copy(), np.ones_like(Y)
    for i in range(Y.shape[0]):
        wet = np.flatnonzero(water[i])
        if wet.size == 0 or abs(Y[i, wet[-1]] + 0.5 * dr - surface[i]) > 0.5 * dr:
            continue
        top = lo = wet[-1]
        while lo > 0 and water[i, lo - 1]:
            lo -= 1
        n, x = top - lo + 1, X[i, lo]
        bottom = Y[i, lo] - 0.5 * dr
        cut = faces.intersection(shapely.LineString([(x, Y[i, lo]), (x, Y[i, lo] - dr)]))  # the bed
        if not cut.is_empty:
            on_face = float(np.max(shapely.get_coordinates(cut)[:, 1]))
            first = shapely.Point(x, on_face + 0.5 * (surface[i] - on_face) / n)
            if faces.distance(first) >= GAP * dr:
                bottom = on_face
        if abs(surface[i] - bottom - n * dr) < 1e-9 * dr:  # a whole column: the lattice as it is
            continue
        spacing = (surface[i] - bottom) / n
        Y[i, lo:top + 1] = bottom + (np.arange(n) + 0.5) * spacing
        stretch[i, lo:top + 1] = spacing / dr
    return Y, stretch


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


def _pore_water(scene):
    """The water in the blocks whose pores hold it: each particle stands for dr² of water and
    dr²/n of block (times its stretch), on a lattice of columns (x1 − x0)/round((x1 − x0)√n/dr)
    apart and rows s = dr²/(n × that) apart from the block's lower-left corner, where the cell
    centre is wet and outside every solid; a column that reaches the surface inside the block is
    laid from its bed to it (`_stretch_columns`, with s for dr), so that the pores hold n times
    the depth (cut at the surface, the pores of Liu et al.'s dam held 2.16 of its 2.5 cm: README,
    Known limits). In a block whose porosity rises to the bed (`isph.porous.bed_porosity`) the
    rows are s apart in the height q that holds as much water at the block's n
    (`isph.porous.pore_height`), so each row still holds dr² of water a column. Returns x, y and
    each point's stretch."""
    dr, xs, ys, stretches = scene.numerics.dr, [], [], []
    faces = open_tank(scene).boundary
    for b in scene.porous:
        if not b.holds_water:
            continue
        columns = max(1, round((b.x1 - b.x0) * np.sqrt(b.porosity) / dr))
        sx = (b.x1 - b.x0) / columns
        sy = dr * dr / (b.porosity * sx)
        X, Q = np.meshgrid(b.x0 + (np.arange(columns) + 0.5) * sx,
                           b.y0 + (np.arange(int((pore_height(b, b.y1) - b.y0) / sy)) + 0.5) * sy, indexing="ij")
        Y, eta = height_in_pores(b, Q), _wave_elevation(scene, X)
        keep = _wet(scene, X, Y, eta)
        for solid in scene.solids:
            keep &= ~solid.contains(X, Y)
        Q, stretch = _stretch_columns(keep, X, Q, pore_height(b, scene.water.level + eta[:, 0]), sy, faces)
        Y = height_in_pores(b, Q)
        xs.append(X[keep])
        ys.append(Y[keep])
        stretches.append(stretch[keep])
    if not xs:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    return np.concatenate(xs), np.concatenate(ys), np.concatenate(stretches)


def _initial_velocity(scene, X, Y, eta):
    """(u, v) of the wave: (26) u = η √(g/d) or the Boussinesq-consistent u = c η/(d + η), v = 0,
    for the paper's wave; the third-order and Euler waves' own (u, v)
    (`isph.theory.SOLITARY_VELOCITIES`)."""
    g, d, a = scene.water.gravity, scene.wave_depth, scene.initial.amplitude
    if scene.initial.kind != "solitary":
        return np.zeros_like(eta), np.zeros_like(eta)
    if scene.initial.theory in SOLITARY_VELOCITIES:
        velocity = SOLITARY_VELOCITIES[scene.initial.theory]
        return velocity(X, Y - (scene.water.level - d), 0.0, a, d, scene.initial.crest_x, g)
    if scene.initial.velocity == "paper":
        return eta * np.sqrt(g / d), np.zeros_like(eta)
    return np.sqrt(g * (d + a)) * eta / (d + eta), np.zeros_like(eta)


def initial_fields(scene, x, y):
    """(u, v, p) of the water at (x, y) at t = 0: the wave's velocity under its surface outside
    the porous blocks (zero elsewhere: in water blocks and the pores), the hydrostatic pressure
    under the still level."""
    eta = _wave_elevation(scene, x)
    moving = y < scene.water.level + eta
    for b in scene.porous:
        moving &= ~b.contains(x, y)
    u, v = (np.where(moving, c, 0.0) for c in _initial_velocity(scene, x, y, eta))
    p = scene.water.density * scene.water.gravity * np.maximum(scene.water.level - y, 0.0)
    return u, v, p


def wall_normals(scene, x, y):
    """The unit normal into the water at each wall particle (x, y): towards its nearest points on
    the open tank's faces, the face's foot along a face and, at a corner, the mean of the two
    faces' (the corner's bisector: the rows behind it are mitred)."""
    rings = [shapely.get_coordinates(r) for r in shapely.get_rings(shapely.get_parts(open_tank(scene)))]
    a = np.concatenate([r[:-1] for r in rings])
    b = np.concatenate([r[1:] for r in rings])
    p = np.column_stack([x, y])
    nearest, distance = nearest_points(p, a, b)
    closest = distance <= distance.min(axis=1, keepdims=True) + 1e-9 * scene.numerics.dr
    normal = np.sum(np.where(closest[..., None], (nearest - p[:, None, :]) / distance[..., None], 0.0), axis=1)
    return normal / np.hypot(*normal.T)[:, None]


@lru_cache(maxsize=16)
def lattice_mass(rho0, dr, h, kernel):
    """(4) m = ρ0 / Σ_j W_ij, the sum taken over the full initial lattice around a particle.

    Every particle gets this mass (a stretched column's, times its stretch): taking (4) over each
    particle's own neighbours would make the free-surface particles (half their neighbours missing)
    heavier, and the rows under them denser than ρ0 at rest, which the pressure solve would then
    push apart.
    """
    reach = int(np.ceil(2 * h / dr))
    k = np.arange(-reach, reach + 1) * dr
    r = np.hypot(*np.meshgrid(k, k))
    return rho0 / sum(kernel_value(kernel, float(rij), h) for rij in r.ravel())


def cell_stretch(scene, m):
    """Each particle's stretch, its cell's height over dr (`_stretch_columns`), from its mass."""
    n = scene.numerics
    return m / lattice_mass(scene.water.density, n.dr, n.h, KERNELS[n.kernel])


def build_particles(scene, h, kernel):
    """Lay out the particles of ``scene``, with the mass (4) and hydrostatic pressure."""
    X, Y, stretch = _water_points(scene)
    x_pores, y_pores, stretch_pores = _pore_water(scene)
    xb, yb, row, share = _boundary_rows(scene)
    order = np.lexsort((yb, xb, row > 0))  # walls, then dummies, each in the lattice's order
    xb, yb, kb = xb[order], yb[order], np.where(row[order] == 0, WALL, DUMMY).astype(np.int8)
    x = np.concatenate([X, x_pores, xb])
    y = np.concatenate([Y, y_pores, yb])
    kind = np.concatenate([np.full(X.size + x_pores.size, FLUID, np.int8), kb])
    u, v, p = np.zeros((3, x.size))
    fluid = slice(0, X.size + x_pores.size)
    u[fluid], v[fluid], p[fluid] = initial_fields(scene, x[fluid], y[fluid])
    parent = np.full(x.size, -1, np.int64)
    walls = np.flatnonzero(kind == WALL)
    dummies = np.flatnonzero(kind == DUMMY)
    if dummies.size:
        _, nearest = cKDTree(np.column_stack([x[walls], y[walls]])).query(
            np.column_stack([x[dummies], y[dummies]]))
        parent[dummies] = walls[nearest]
    m = np.full(x.size, lattice_mass(scene.water.density, scene.numerics.dr, h, kernel))
    m[:X.size] *= stretch
    m[X.size:X.size + x_pores.size] *= stretch_pores
    m[X.size + x_pores.size:] *= share[order]
    return Particles(x=x, y=y, u=u, v=v, p=p, rho=np.full_like(x, scene.water.density), m=m,
                     kind=kind, parent=parent)
