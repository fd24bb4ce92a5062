"""Free-surface elevation measured from the particles, used by the run and by the analysis.

At a station x the water surface is where the kernel-smoothed fluid volume fraction
c(y) = Σ_j V_j W(|(x, y) − r_j|, h), V_j = dr² (dr²/n in a block whose pores hold the water,
`isph.porous.particle_volume`), first falls through 1/2 going up from inside the
water (for particles filling cells of side dr up to a flat surface this is exactly the top of the
cells; drops above the water are not counted). η = y − level.
"""

import numpy as np
from scipy.optimize import least_squares

from isph.jit import jit, pjit, prange
from isph.kernels import kernel_value


@jit
def _fraction(xq, y, x_sorted, ys_sorted_by_x, lo, hi, h, kernel, volume):
    """c(y) at the station xq from the particles lo..hi-1 (sorted by x, as their ``volume``). A
    particle 2h or more above or below y adds W = 0 and is passed over, as most of a station's
    column is (README, Speed)."""
    c = 0.0
    for j in range(lo, hi):
        dy = y - ys_sorted_by_x[j]
        if abs(dy) >= 2.0 * h:
            continue
        c += volume[j] * kernel_value(kernel, np.sqrt((xq - x_sorted[j]) ** 2 + dy ** 2), h)
    return c


@pjit
def _elevations(ys_sorted_by_x, x_sorted, stations, h, kernel, volume):
    """Up from inside the water in steps of h/2 until c < 1/2, then in steps of h/8 inside the
    last step, and linearly between the last two values."""
    out = np.full(stations.size, np.nan)
    step = h / 2.0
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
            c = _fraction(xq, y, x_sorted, ys_sorted_by_x, lo, hi, h, kernel, volume)
            if c < 0.5:
                fine = y - step
                for _ in range(4):
                    fine += step / 4.0
                    c = _fraction(xq, fine, x_sorted, ys_sorted_by_x, lo, hi, h, kernel, volume)
                    if c < 0.5:
                        out[q] = fine - (step / 4.0) * (0.5 - c) / (c_prev - c) if c_prev > c else fine
                        break
                    c_prev = c
                break
            c_prev = c
            y += step
    return out


def surface_height(x, y, stations, dr, h, kernel, volume=None):
    """y of the free surface above each station (NaN where no water is within 2h); ``volume``:
    each particle's share of the medium, dr² where not given."""
    order = np.argsort(x, kind="stable")
    volume = np.full(x.size, dr * dr) if volume is None else volume[order]
    return _elevations(y[order], x[order], np.asarray(stations, float), h, kernel, volume)


def crest(x, y, dr, h, kernel, level, depth, volume=None):
    """Crest height H above ``level`` and crest position x_c: the least-squares fit of
    η = H sech²(k (x − x_c)), the form of (25), to the surface on stations dr apart over the crest
    ± 1.44/k0 (where (25) is above a fifth of its height; k0 = √(3H/(4d³)) from the peak). The
    highest point of the particle surface alone jumps by up to a particle spacing as surface
    particles rise and settle; the fit uses the whole crest, with a soft-L1 loss of scale dr/4 so
    that one particle lifted above the others moves it little. ``volume`` as in `surface_height`."""
    coarse = np.arange(x.min() + 2 * dr, x.max() - 2 * dr, 4 * dr)
    eta = surface_height(x, y, coarse, dr, h, kernel, volume) - level
    k_peak = int(np.nanargmax(eta))
    peak, x_peak = max(eta[k_peak], dr), coarse[k_peak]
    return fit_crest_near(lambda stations: surface_height(x, y, stations, dr, h, kernel, volume) - level,
                          peak, x_peak, depth, dr)


def fit_crest_near(elevation, peak, x_peak, depth, dr):
    """`fit_crest` on stations dr apart over x_peak ± 1.44/k0, k0 = √(3 peak/(4d³)), with η at them
    from ``elevation(stations)``: the fit of `crest`, of a potential flow's crest and of the
    reference wave's own."""
    k0 = np.sqrt(3.0 * peak / (4.0 * depth**3))
    stations = np.arange(x_peak - 1.44 / k0, x_peak + 1.44 / k0, dr)
    return fit_crest(stations, elevation(stations), peak, x_peak, k0, dr)


def fit_crest(stations, eta, peak, x_peak, k0, dr):
    """The fit of `crest` to the elevations ``eta`` at ``stations`` (NaN where dry), started from
    the peak's height, position and k0; returns the crest height and position."""
    wet = np.isfinite(eta)
    stations, eta = stations[wet], eta[wet]

    def misfit(q):
        return q[0] / np.cosh(q[2] * (stations - q[1])) ** 2 - eta

    def jacobian(q):
        """∂/∂(H, x_c, k) of H sech²(k(x − x_c)): sech², 2Hk sech² tanh, −2H(x − x_c) sech² tanh."""
        s = stations - q[1]
        sech2 = 1.0 / np.cosh(q[2] * s) ** 2
        twice = 2.0 * q[0] * sech2 * np.tanh(q[2] * s)
        return np.column_stack([sech2, twice * q[2], -twice * s])

    fit = least_squares(misfit, [peak, x_peak, k0], jac=jacobian, loss="soft_l1", f_scale=0.25 * dr,
                        bounds=([0.0, stations[0], 0.2 * k0], [3.0 * peak, stations[-1], 5.0 * k0]))
    return float(fit.x[0]), float(fit.x[1])
