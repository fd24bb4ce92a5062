"""The run-up on a sloping bed: the highest point of its sloping faces that the water wets,
above the still-water level (Synolakis 1987: R, the shoreline's highest elevation)."""

import numpy as np

REACH = 1.5  # / dr: a fluid particle this close to a sloping face wets it (its centre stands dr/2
# off a face the water covers, `isph.particles`; the wall contact keeps it dr/4 off at least)


def sloping_faces(scene):
    """(a, b), corners (n, 2) each, of the solids' faces that are neither horizontal nor vertical."""
    a, b = [], []
    for solid in scene.solids:
        corners = solid.corners
        after = np.roll(corners, -1, axis=0)
        slope = (corners[:, 0] != after[:, 0]) & (corners[:, 1] != after[:, 1])
        a.append(corners[slope])
        b.append(after[slope])
    return (np.concatenate(a), np.concatenate(b)) if a else (np.zeros((0, 2)), np.zeros((0, 2)))


def runup(faces, x, y, dr, level):
    """R: the largest y + dr/2 − level of a fluid particle (x, y) within REACH dr of a sloping
    face, the top of the cell it stands for (0 at rest: the top row's centres are dr/2 under the
    still level); NaN without sloping faces or with none wet."""
    a, b = faces
    best = -np.inf
    for ak, bk in zip(a, b):
        lo, hi = np.minimum(ak, bk) - REACH * dr, np.maximum(ak, bk) + REACH * dr
        i = np.flatnonzero((x > lo[0]) & (x < hi[0]) & (y > lo[1]) & (y < hi[1]))
        if not i.size:
            continue
        p, along = np.column_stack([x[i], y[i]]), bk - ak
        t = np.clip((p - ak) @ along / (along @ along), 0.0, 1.0)
        near = np.hypot(*(p - ak - t[:, None] * along).T) < REACH * dr
        if near.any():
            best = max(best, float(y[i][near].max()))
    return best + 0.5 * dr - level if np.isfinite(best) else np.nan
