"""Pressure probes: the pressure at fixed points, as a laboratory's pressure transducers give it.

p(r) = Σ_j p_j V_j W(|r − r_j|, h) / Σ_j V_j W(|r − r_j|, h), V_j = m_j/ρ_j, over the fluid and
wall particles (the wall particles carry the pressure the PPE (11) solves for at the wall, so a
probe on a wall's face reads the wall's pressure); the Shepard normalisation makes the estimate
exact for a constant pressure however truncated the kernel. A probe with no fluid particle within
2h is dry: NaN.
"""

import numpy as np
from scipy.spatial import cKDTree

from isph.kernels import kernel_value


def probe_pressure(points, x, y, p, volume, fluid, h, kernel):
    """The pressure at each (x, y) of ``points`` from the particles (x, y, p, volume V_j);
    ``fluid`` marks the fluid particles, which alone make a probe wet."""
    out = np.full(len(points), np.nan)
    if not len(points):
        return out
    tree = cKDTree(np.column_stack([x, y]))
    for k, near in enumerate(tree.query_ball_point(np.asarray(points, float), 2.0 * h)):
        near = np.asarray(near, int)
        if not np.any(fluid[near]):
            continue
        r = np.hypot(x[near] - points[k][0], y[near] - points[k][1])
        w = volume[near] * np.array([kernel_value(kernel, float(rj), h) for rj in r])
        out[k] = np.sum(w * p[near]) / np.sum(w)
    return out
