"""Free-surface elevation measured from the particles, used by the run and by the analysis.

At a station x the water surface is where the kernel-smoothed fluid volume fraction
c(y) = Σ_j V_j W(|(x, y) − r_j|, h), V_j = dr², first falls through 1/2 going up from inside the
water (for particles filling cells of side dr up to a flat surface this is exactly the top of the
cells; drops above the water are not counted). η = y − level.
"""

import numpy as np

from isph.jit import pjit, prange
from isph.kernels import kernel_value


@pjit
def _elevations(ys_sorted_by_x, x_sorted, stations, h, kernel, volume):
    out = np.full(stations.size, np.nan)
    dy = h / 8.0
    for q in prange(stations.size):
        xq = stations[q]
        lo = np.searchsorted(x_sorted, xq - 2.0 * h)
        hi = np.searchsorted(x_sorted, xq + 2.0 * h)
        if hi <= lo:
            continue
        bottom = np.inf
        top = -np.inf
        for j in range(lo, hi):
            bottom = min(bottom, ys_sorted_by_x[j])
            top = max(top, ys_sorted_by_x[j])
        y = bottom + h
        c_prev = 1.0
        while y < top + 2.0 * h:
            c = 0.0
            for j in range(lo, hi):
                r = np.sqrt((xq - x_sorted[j]) ** 2 + (y - ys_sorted_by_x[j]) ** 2)
                c += volume * kernel_value(kernel, r, h)
            if c < 0.5:
                out[q] = y - dy * (0.5 - c) / (c_prev - c) if c_prev > c else y
                break
            c_prev = c
            y += dy
    return out


def surface_height(x, y, stations, dr, h, kernel):
    """y of the free surface above each station (NaN where no water is within 2h)."""
    order = np.argsort(x, kind="stable")
    return _elevations(y[order], x[order], np.asarray(stations, float), h, kernel, dr * dr)


def crest(x, y, dr, h, kernel, level):
    """Crest elevation above ``level`` and crest position: the highest of stations 4 dr apart
    along the water, then refined on stations dr/2 apart and a parabola through the top three."""
    coarse = np.arange(x.min() + 2 * dr, x.max() - 2 * dr, 4 * dr)
    x0 = coarse[np.nanargmax(surface_height(x, y, coarse, dr, h, kernel))]
    stations = x0 + 0.5 * dr * np.arange(-8, 9)
    eta = surface_height(x, y, stations, dr, h, kernel) - level
    k = int(np.nanargmax(eta))
    if 0 < k < eta.size - 1 and np.isfinite(eta[k - 1]) and np.isfinite(eta[k + 1]):
        a, b, c = eta[k - 1], eta[k], eta[k + 1]
        denom = a - 2 * b + c
        if denom < 0:
            s = 0.5 * (a - c) / denom
            return b - 0.25 * (a - c) * s, stations[k] + s * 0.5 * dr
    return eta[k], stations[k]
