"""Convergence of a dr sweep: the observed order of an error by least squares with its standard
error, and the Richardson-extrapolated value of a quantity (the convergence page)."""

import numpy as np


def observed_order(dr, error):
    """p and its standard error from the least-squares line log|e| = log C + p log dr."""
    dr, error = np.asarray(dr, float), np.abs(np.asarray(error, float))
    if dr.size < 2:
        return np.nan, np.nan
    if dr.size == 2:
        return float(np.log(error[1] / error[0]) / np.log(dr[1] / dr[0])), np.nan
    (p, _), cov = np.polyfit(np.log(dr), np.log(error), 1, cov=True)
    return float(p), float(np.sqrt(cov[0, 0]))


def richardson(dr, value, order, order_error=np.nan):
    """The dr → 0 limit of value = V∞ + C dr^p from the two finest spacings (Richardson):
    V∞ = V1 + (V1 − V2)/((dr2/dr1)^p − 1), with p the method's observed order (the exact case's);
    its uncertainty is half the spread of the limits at p ± its standard error."""
    dr, value = np.asarray(dr, float), np.asarray(value, float)
    if dr.size < 2 or not np.isfinite(order) or order <= 0:
        return np.nan, np.nan
    fine, next_ = np.argsort(dr)[:2]

    def limit(p):
        return value[fine] + (value[fine] - value[next_]) / ((dr[next_] / dr[fine]) ** p - 1.0)

    spread = (abs(limit(order + order_error) - limit(max(order - order_error, 0.1)))
              if np.isfinite(order_error) else np.nan)
    return float(limit(order)), float(0.5 * spread)
