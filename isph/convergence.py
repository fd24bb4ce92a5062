"""Convergence of a dr sweep: the observed order of an error, and the Richardson-extrapolated
value of a quantity, each by least squares with its standard error (the convergence page)."""

import numpy as np
from scipy.optimize import curve_fit


def observed_order(dr, error):
    """p and its standard error from the least-squares line log|e| = log C + p log dr."""
    dr, error = np.asarray(dr, float), np.abs(np.asarray(error, float))
    if dr.size < 2:
        return np.nan, np.nan
    if dr.size == 2:
        return float(np.log(error[1] / error[0]) / np.log(dr[1] / dr[0])), np.nan
    (p, _), cov = np.polyfit(np.log(dr), np.log(error), 1, cov=True)
    return float(p), float(np.sqrt(cov[0, 0]))


def richardson(dr, value):
    """The dr → 0 limit V∞ of value = V∞ + C dr^p, by least squares over the sweep (V∞, C and p
    free, p in 0.25-4; three points at least), with the standard errors of V∞ and p; with two
    points, the first-order limit and no error."""
    dr, value = np.asarray(dr, float), np.asarray(value, float)
    if dr.size < 2:
        return {"limit": np.nan, "limit_error": np.nan, "order": np.nan, "order_error": np.nan}
    if dr.size == 2:
        slope = (value[1] - value[0]) / (dr[1] - dr[0])
        return {"limit": float(value[0] - slope * dr[0]), "limit_error": np.nan, "order": 1.0,
                "order_error": np.nan}
    scale = dr.max()

    def model(x, limit, c, p):
        return limit + c * (x / scale) ** p

    fine = int(np.argmin(dr))
    guess = [value[fine], value[int(np.argmax(dr))] - value[fine], 1.0]
    try:
        q, cov = curve_fit(model, dr, value, p0=guess, bounds=([-np.inf, -np.inf, 0.25], [np.inf, np.inf, 4.0]),
                           maxfev=20000)
        errors = np.sqrt(np.diag(cov)) if dr.size > 3 else np.full(3, np.nan)
    except RuntimeError:  # no fit: the sweep is not in its asymptotic range
        return {"limit": np.nan, "limit_error": np.nan, "order": np.nan, "order_error": np.nan}
    return {"limit": float(q[0]), "limit_error": float(errors[0]), "order": float(q[2]),
            "order_error": float(errors[2])}
