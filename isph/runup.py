"""The run-up on a sloping bed: the highest point of its sloping faces that the water wets,
above the still-water level (Synolakis 1987: R, the shoreline's highest elevation)."""

import numpy as np

from isph.walls import nearest_points

REACH = 1.5  # / dr: a fluid particle this close to a sloping face wets it (its centre stands dr/2
# off a face the water covers, `isph.particles`; the wall contact keeps it dr/4 off at least)


def sloping_faces(scene):
    """(a, b), corners (n, 2) each, of the solids' faces that are neither horizontal nor vertical."""
    a, b = [], []
    for solid in scene.solids:
        start, end = solid.faces
        slope = (start[:, 0] != end[:, 0]) & (start[:, 1] != end[:, 1])
        a.append(start[slope])
        b.append(end[slope])
    return (np.concatenate(a), np.concatenate(b)) if a else (np.zeros((0, 2)), np.zeros((0, 2)))


def has_sloping_face(scene):
    """Whether a solid of the scene has a face neither horizontal nor vertical."""
    return len(sloping_faces(scene)[0]) > 0


def runup(faces, x, y, dr, level, stretch=1.0):
    """R: the largest y + s dr/2 − level of a fluid particle (x, y) within REACH dr of a sloping
    face, the top of the cell it stands for, s its stretch (the cell's height over dr,
    `isph.particles`; 0 at rest: the top row's cells end at the still level); NaN without sloping
    faces or with none wet."""
    a, b = faces
    if not len(a):
        return np.nan
    lo, hi = np.minimum(a, b).min(axis=0) - REACH * dr, np.maximum(a, b).max(axis=0) + REACH * dr
    i = np.flatnonzero((x > lo[0]) & (x < hi[0]) & (y > lo[1]) & (y < hi[1]))
    wet = i[np.min(nearest_points(np.column_stack([x[i], y[i]]), a, b)[1], axis=1) < REACH * dr] if i.size else i
    return float((y + 0.5 * dr * stretch)[wet].max()) - level if wet.size else np.nan
