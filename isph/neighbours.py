"""Neighbour search: a cell linked list with square cells of side 2h (the paper's Fig. 1).

The cell list is a counting sort of the particles by cell, rebuilt every call in O(N). The pairs
are stored row by row (CSR): the neighbours of particle i are ``nbr[ptr[i]:ptr[i+1]]``, in a fixed
order (cells row by row, then particle index), with the kernel W_ij, its gradient ∇_i W_ij and the
Laplacian factor F_ij = r_ij·∇_i W_ij / (|r_ij|² + η²) of (9) and (11), η = 0.1 h.
"""

from dataclasses import dataclass

import numpy as np

from isph.jit import jit, pjit, prange
from isph.kernels import kernel_derivative, kernel_value


@dataclass
class Pairs:
    """Neighbour pairs (i, j ≠ i, |r_ij| < 2h) of one particle configuration, in CSR order."""

    ptr: np.ndarray
    nbr: np.ndarray
    w: np.ndarray
    gx: np.ndarray
    gy: np.ndarray
    f: np.ndarray


@dataclass(frozen=True)
class Grid:
    """The box the cells tile: lower-left corner, cell side (2h) and cell counts."""

    x0: float
    y0: float
    side: float
    nx: int
    ny: int

    @classmethod
    def covering(cls, xmin, ymin, xmax, ymax, h):
        side = 2.0 * h
        return cls(xmin, ymin, side, int(np.ceil((xmax - xmin) / side)) + 1,
                   int(np.ceil((ymax - ymin) / side)) + 1)

    def contains(self, x, y):
        """Mask of the particles inside the box the cells cover."""
        return ((x >= self.x0) & (y >= self.y0) & (x < self.x0 + self.nx * self.side)
                & (y < self.y0 + self.ny * self.side))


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


@pjit
def _pairs(x, y, h, kernel, nx, ny, start, order, cell):
    n = x.size
    reach2 = 4.0 * h * h
    eta2 = (0.1 * h) ** 2
    xs = x[order]  # coordinates in cell order: the inner loops read memory in sequence
    ys = y[order]
    count = np.zeros(n + 1, np.int64)
    for i in prange(n):
        cx, cy = cell[i] % nx, cell[i] // nx
        k = 0
        for by in range(max(cy - 1, 0), min(cy + 2, ny)):
            for bx in range(max(cx - 1, 0), min(cx + 2, nx)):
                c = by * nx + bx
                for s in range(start[c], start[c + 1]):
                    if (x[i] - xs[s]) ** 2 + (y[i] - ys[s]) ** 2 < reach2 and order[s] != i:
                        k += 1
        count[i + 1] = k
    ptr = np.cumsum(count)
    m = ptr[n]
    nbr = np.empty(m, np.int64)
    w = np.empty(m)
    gx = np.empty(m)
    gy = np.empty(m)
    f = np.empty(m)
    for i in prange(n):
        cx, cy = cell[i] % nx, cell[i] // nx
        k = ptr[i]
        for by in range(max(cy - 1, 0), min(cy + 2, ny)):
            for bx in range(max(cx - 1, 0), min(cx + 2, nx)):
                c = by * nx + bx
                for s in range(start[c], start[c + 1]):
                    dx = x[i] - xs[s]
                    dy = y[i] - ys[s]
                    r2 = dx * dx + dy * dy
                    if r2 < reach2 and order[s] != i:
                        j = order[s]
                        r = np.sqrt(r2)
                        dwdr = kernel_derivative(kernel, r, h)
                        nbr[k] = j
                        w[k] = kernel_value(kernel, r, h)
                        gx[k] = dwdr * dx / r
                        gy[k] = dwdr * dy / r
                        f[k] = dwdr * r / (r2 + eta2)
                        k += 1
    return ptr, nbr, w, gx, gy, f


def find_pairs(x, y, h, kernel, grid):
    """All pairs closer than 2h. Every particle must lie inside ``grid`` (checked by the caller)."""
    start, order, cell = _cell_sort(x, y, grid.x0, grid.y0, grid.side, grid.nx, grid.ny)
    return Pairs(*_pairs(x, y, h, kernel, grid.nx, grid.ny, start, order, cell))
