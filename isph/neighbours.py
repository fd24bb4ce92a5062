"""Neighbour search: a cell linked list (the paper's Fig. 1), with a Verlet skin.

The cell list is a counting sort of the particles by cell, rebuilt every search in O(N); the
cells are squares of side 2h + skin, so the 3 × 3 cells around a particle hold every particle
within the search radius 2h + skin. The pairs are stored row by row (CSR): the neighbours of
particle i are ``nbr[ptr[i]:ptr[i+1]]``, in a fixed order (cells row by row, then particle index),
with the kernel W_ij, its gradient ∇_i W_ij and the Laplacian factor
F_ij = r_ij·∇_i W_ij / (|r_ij|² + η²) of (9) and (11), η = 0.1 h; all three are exactly zero for
the pairs between 2h and 2h + skin, so sums over the list are sums over |r_ij| < 2h.

The skin lets a list found at one configuration serve a later one (`refresh_pairs`): as long as
no particle has moved more than skin/2 since the search, every pair now closer than 2h is in it.
"""

from dataclasses import dataclass, field

import numpy as np

from isph.jit import jit, pjit, prange
from isph.kernels import kernel_derivative, kernel_value


@dataclass
class Pairs:
    """Neighbour pairs (i, j ≠ i, |r_ij| < 2h + skin at the search) in CSR order, with the
    kernel terms; ``x``, ``y`` are the positions of the search (kept, so that a later step can
    tell how far the particles have moved since)."""

    ptr: np.ndarray
    nbr: np.ndarray
    w: np.ndarray
    gx: np.ndarray
    gy: np.ndarray
    f: np.ndarray
    x: np.ndarray = None
    y: np.ndarray = None
    skin: float = 0.0


@dataclass(frozen=True)
class Grid:
    """The box the cells tile: lower-left corner, cell side and cell counts."""

    x0: float
    y0: float
    side: float
    nx: int
    ny: int

    @classmethod
    def covering(cls, xmin, ymin, xmax, ymax, side):
        return cls(xmin, ymin, side, int(np.ceil((xmax - xmin) / side)) + 1,
                   int(np.ceil((ymax - ymin) / side)) + 1)

    def reaching(self, top):
        """This grid, or one with more rows above it, the same cells numbered the same, whose rows
        reach above ``top``: water thrown over the tank's walls (the tank has no lid)."""
        rows = int((top - self.y0) / self.side) + 1
        return self if rows <= self.ny else Grid(self.x0, self.y0, self.side, self.nx, rows)


@jit
def _kernel_terms(kernel, h, eta2, dx, dy, r2, k, w, gx, gy, f):
    r = np.sqrt(r2)
    dwdr = kernel_derivative(kernel, r, h)
    w[k] = kernel_value(kernel, r, h)
    gx[k] = dwdr * dx / r
    gy[k] = dwdr * dy / r
    f[k] = dwdr * r / (r2 + eta2)


@jit
def _cell_sort(x, y, x0, y0, side, nx, ny):
    """Counting sort of particles by cell: returns (cell start offsets, particle order, cell of i)."""
    n = x.size
    cell = np.empty(n, np.int64)
    start = np.zeros(nx * ny + 1, np.int64)
    for i in range(n):
        c = int((y[i] - y0) / side) * nx + int((x[i] - x0) / side)
        cell[i] = c
        start[c + 1] += 1
    for c in range(nx * ny):
        start[c + 1] += start[c]
    fill = start[:-1].copy()
    order = np.empty(n, np.int64)
    for i in range(n):
        order[fill[cell[i]]] = i
        fill[cell[i]] += 1
    return start, order, cell


@jit
def _candidate_offsets(rows, nx, ny, start, cell):
    """Where each row's candidates start in a scratch list: after the particles in the 3 × 3
    cells of the rows before it (a cell row's three cells are contiguous in ``start``)."""
    offsets = np.zeros(rows + 1, np.int64)
    for i in range(rows):
        cx, cy = cell[i] % nx, cell[i] // nx
        lo, hi = max(cx - 1, 0), min(cx + 2, nx)
        k = 0
        for by in range(max(cy - 1, 0), min(cy + 2, ny)):
            k += start[by * nx + hi] - start[by * nx + lo]
        offsets[i + 1] = offsets[i] + k
    return offsets


@pjit
def _scan(x, y, rows, reach, nx, ny, start, order, cell, offsets, scratch, count):
    """Each row's neighbours closer than ``reach``, in cell order, into ``scratch`` from its
    offset, and their number into ``count[i + 1]``: one pass, where counting first and filling
    after scanned the cells twice."""
    reach2 = reach * reach
    xs = x[order]  # coordinates in cell order: the inner loops read memory in sequence
    ys = y[order]
    for i in prange(rows):
        cx, cy = cell[i] % nx, cell[i] // nx
        k = offsets[i]
        for by in range(max(cy - 1, 0), min(cy + 2, ny)):
            for bx in range(max(cx - 1, 0), min(cx + 2, nx)):
                c = by * nx + bx
                for s in range(np.uint64(start[c]), np.uint64(start[c + 1])):
                    if (x[i] - xs[s]) ** 2 + (y[i] - ys[s]) ** 2 < reach2 and order[s] != i:
                        scratch[k] = order[s]
                        k += 1
        count[i + 1] = k - offsets[i]


@pjit
def _compact(offsets, scratch, ptr, nbr):
    """The rows' neighbours from the scratch list, end to end (CSR)."""
    for i in prange(ptr.size - 1):
        for k in range(ptr[i + 1] - ptr[i]):
            nbr[ptr[i] + k] = scratch[offsets[i] + k]


@pjit
def _refresh(x, y, h, kernel, ptr, nbr, w, gx, gy, f):
    eta2 = (0.1 * h) ** 2
    for i in prange(ptr.size - 1):
        for k in range(np.uint64(ptr[i]), np.uint64(ptr[i + 1])):
            j = np.uint32(nbr[k])
            dx = x[i] - x[j]
            dy = y[i] - y[j]
            _kernel_terms(kernel, h, eta2, dx, dy, dx * dx + dy * dy, k, w, gx, gy, f)


class PairBuffers:
    """Arrays the pairs are written into, kept from one search to the next and grown when a
    search needs more room: fresh arrays at every search cost their page faults (README, Speed)."""

    def __init__(self):
        self.nbr = np.empty(0, np.int64)
        self.values = np.empty((4, 0))
        self.scratch = np.empty(0, np.int32)  # the candidates' scan (`_scan`)

    @staticmethod
    def _room(a, m):
        """``a``, or a fresh array with room for 1.2 m along its last axis where it has less than m."""
        return a if a.shape[-1] >= m else np.empty((*a.shape[:-1], int(1.2 * m)), a.dtype)

    def take_scratch(self, m):
        self.scratch = self._room(self.scratch, m)
        return self.scratch[:m]

    def take(self, m):
        self.nbr, self.values = self._room(self.nbr, m), self._room(self.values, m)
        w, gx, gy, f = self.values[:, :m]
        return self.nbr[:m], w, gx, gy, f


def find_pairs(x, y, h, kernel, grid, rows=None, buffers=None, skin=0.0):
    """The pairs closer than 2h + skin of particles 0..rows-1 (default: all) with any particle,
    written into ``buffers`` (a `PairBuffers`; by default fresh arrays). Every particle must lie
    inside ``grid`` (checked by the caller), whose cells are at least 2h + skin wide."""
    reach = 2.0 * h + skin
    if grid.side < reach:
        raise ValueError(f"cells of side {grid.side} m are narrower than the search radius {reach} m")
    start, order, cell = _cell_sort(x, y, grid.x0, grid.y0, grid.side, grid.nx, grid.ny)
    rows = x.size if rows is None else rows
    buffers = buffers or PairBuffers()
    offsets = _candidate_offsets(rows, grid.nx, grid.ny, start, cell)
    scratch, count = buffers.take_scratch(int(offsets[-1])), np.zeros(rows + 1, np.int64)
    _scan(x, y, rows, reach, grid.nx, grid.ny, start, order, cell, offsets, scratch, count)
    ptr = np.cumsum(count)
    arrays = buffers.take(int(ptr[-1]))
    _compact(offsets, scratch, ptr, arrays[0])
    _refresh(x, y, h, kernel, ptr, *arrays)  # the kernel terms in a loop of their own: inside the
    # branching scan they took about twice their time there (README, Speed)
    return Pairs(ptr, *arrays, x=x.copy(), y=y.copy(), skin=skin)


def refresh_pairs(pairs, x, y, h, kernel):
    """``pairs`` re-evaluated at the positions x, y, in place, when no particle has moved more
    than skin/2 since the search (then it holds every pair now closer than 2h); returns whether
    it could. The search positions stay the reference, however often a list is refreshed."""
    moved = np.sqrt(np.max((x - pairs.x) ** 2 + (y - pairs.y) ** 2))
    if pairs.skin == 0.0 or 2.0 * moved >= pairs.skin:
        return False
    _refresh(x, y, h, kernel, pairs.ptr, pairs.nbr, pairs.w, pairs.gx, pairs.gy, pairs.f)
    return True


@dataclass
class NeighbourList:
    """The pairs of particles 0..rows-1 at the latest positions: the list in hand re-evaluated there
    while no particle has moved more than skin/2 since its search (`refresh_pairs`), else a new
    search (`find_pairs`) into the same buffers."""

    h: float
    kernel: int
    grid: Grid
    skin: float
    rows: int
    pairs: Pairs = None
    buffers: PairBuffers = field(default_factory=PairBuffers)

    def update(self, x, y):
        """The pairs at (x, y)."""
        if self.pairs is None or not refresh_pairs(self.pairs, x, y, self.h, self.kernel):
            self.grid = self.grid.reaching(y.max())
            self.pairs = find_pairs(x, y, self.h, self.kernel, self.grid, self.rows, self.buffers, self.skin)
        return self.pairs
