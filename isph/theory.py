"""Closed-form results the model is checked against (the paper's equation numbers)."""

import numpy as np


def solitary_celerity(a, d, g):
    """c = √(g(d + a)), with (25)."""
    return np.sqrt(g * (d + a))


def solitary_elevation(x, t, a, d, x0, g):
    """(25) η(x, t) = a sech²(√(3a/(4d³)) (x − x0 − ct)) (Boussinesq; Lo & Shao 2002)."""
    k = np.sqrt(3.0 * a / (4.0 * d**3))
    return a / np.cosh(k * (np.asarray(x) - x0 - solitary_celerity(a, d, g) * t)) ** 2


def mean_relative_error(model, reference):
    """Mean over samples of |model − reference| / reference, in per cent (the paper's measure)."""
    model, reference = np.asarray(model, float), np.asarray(reference, float)
    return float(100.0 * np.mean(np.abs(model - reference) / np.abs(reference)))
