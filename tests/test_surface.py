"""The free surface measured from particles, and the crest fitted to it."""

from pathlib import Path

import numpy as np
import pytest

from isph.kernels import KERNELS
from isph.surface import crest, fit_crest, surface_height

DR, D, A, X0 = 0.01, 0.2, 0.06, 1.5
H = 1.3 * DR


def wave_particles(phase=0.0):
    """Particles on a dr lattice filling the water under (25) η = a sech²(k(x − x0)), shifted
    vertically by ``phase`` dr (the lattice does not line up with the surface)."""
    k = np.sqrt(3 * A / (4 * D**3))
    x, y = np.meshgrid(np.arange(DR / 2, 3.0, DR), np.arange(DR / 2, D + A + DR, DR) + phase * DR)
    keep = y < D + A / np.cosh(k * (x - X0)) ** 2
    return x[keep], y[keep]


def test_flat_surface_is_the_top_of_the_cells():
    x, y = np.meshgrid(np.arange(DR / 2, 1.0, DR), np.arange(DR / 2, D, DR))
    eta = surface_height(x.ravel(), y.ravel(), [0.3, 0.5, 0.7], DR, H, KERNELS["cubic"])
    assert eta == pytest.approx(D, abs=0.02 * DR)


@pytest.mark.parametrize("phase", [0.0, 0.25, 0.5])
def test_crest_fit_finds_the_height_and_position(phase):
    """The lattice fills the wave in steps of dr, so the fit is held to a quarter of a spacing
    in height (0.4 % of a here) and a spacing in position."""
    x, y = wave_particles(phase)
    height, position = crest(x, y, DR, H, KERNELS["cubic"], D, D)
    assert height == pytest.approx(A, abs=0.25 * DR)
    assert position == pytest.approx(X0, abs=DR)


def test_the_crest_fit_lands_on_an_exact_wave():
    """Elevations exactly H sech²(k(x − x_c)): from a start 10 % off in height, half a spacing off
    in position and 20 % off in k, the fit (with its Jacobian) lands on H and x_c to 10⁻⁶ of them,
    where least_squares stops at a relative change of 10⁻⁸."""
    k = np.sqrt(3 * A / (4 * D**3))
    stations = np.arange(X0 - 1.44 / k, X0 + 1.44 / k, DR)
    eta = A / np.cosh(k * (stations - X0)) ** 2
    height, position = fit_crest(stations, eta, 1.1 * A, X0 + DR / 2, 0.8 * k, DR)
    assert height == pytest.approx(A, rel=1e-6)
    assert position == pytest.approx(X0, rel=1e-6)


def test_a_heap_on_the_crest_moves_the_fit_little():
    """Three particles one spacing above the crest raise the highest surface point by about a
    spacing (measured 0.98 dr); the fitted height moves by under a tenth of one (measured 0.05)."""
    x, y = wave_particles()
    near = np.arange(X0 - 0.1, X0 + 0.1, DR / 2)
    base, _ = crest(x, y, DR, H, KERNELS["cubic"], D, D)
    peak = np.nanmax(surface_height(x, y, near, DR, H, KERNELS["cubic"]))
    top = y[np.abs(x - X0) < DR / 2].max()
    x = np.r_[x, X0 + DR * np.arange(-1, 2)]
    y = np.r_[y, np.full(3, top + DR)]
    heaped, _ = crest(x, y, DR, H, KERNELS["cubic"], D, D)
    assert np.nanmax(surface_height(x, y, near, DR, H, KERNELS["cubic"])) - peak > 0.5 * DR
    assert abs(heaped - base) < 0.1 * DR


def test_front_against_the_measured_front():
    """A front that follows the measurement shifted by 0.1 a has an RMS and a largest difference of
    exactly 0.1 in Z; measured points after the run's end or beyond the far wall are left out."""
    import xarray as xr

    from isph.analysis import against_measured_front, read_measured_front
    from isph.scene import load_scene

    root = Path(__file__).resolve().parent.parent
    scene = load_scene(root / "data" / "scenes" / "dam_break.toml", [])
    T, Z = read_measured_front(root / "data" / "reference" / "martin_moyce1952_surge_front.csv")
    a = scene.water_blocks[0].x1 - scene.water_blocks[0].x0
    scale = np.sqrt(2 * scene.water.gravity / a)  # T = t scale
    t = np.union1d(np.linspace(0.0, 0.7, 71), T[T < 0.7 * scale] / scale)  # samples at the measured times too
    front = a * (np.interp(t * scale, T, Z) + 0.1)
    ds = xr.Dataset({"sample_time": ("sample", t), "front_x": ("sample", front)}, attrs={"scene": scene})
    out = against_measured_front(ds, (T, Z))
    reached = (T <= 0.7 * scale) & (Z * a < scene.tank.length)
    assert out["T"] == T[reached].tolist() and len(out["T"]) == 4
    assert out["rms"] == pytest.approx(0.1, abs=1e-9) and out["largest"] == pytest.approx(0.1, abs=1e-9)


def test_the_running_median_of_the_runup_ignores_a_hop_of_a_few_samples():
    """The run-up is held to the law by its running median (isph.analysis.RUNUP_WINDOW): over
    0.1 s of samples 0.01 s apart, three samples of a particle hopping 0.05 m up the slope leave a
    steady 0.02 m untouched, while a rise that lasts the window moves it."""
    from isph.analysis import RUNUP_WINDOW, running_median

    t = np.round(np.arange(0.0, 1.0, 0.01), 10)
    hop = np.where((t >= 0.5) & (t < 0.53), 0.07, 0.02)
    assert np.nanmax(hop) == 0.07 and np.nanmax(running_median(t, hop, RUNUP_WINDOW)) == 0.02
    rise = np.where(t >= 0.5, 0.07, 0.02)
    assert running_median(t, rise, RUNUP_WINDOW)[-1] == 0.07
