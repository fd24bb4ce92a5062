"""The initial water as the particles lay it (isph.particles: each column laid evenly from its bed
to the surface)."""

import numpy as np
import pytest
import shapely

from isph.analysis import reference_wave
from isph.build import build
from isph.particles import cell_stretch, open_tank
from isph.porous import particle_volume
from isph.scene import load_scene
from isph.surface import surface_height

EXACT = "data/scenes/solitary_exact.toml"


def laid_wave(theory, dr):
    scene = load_scene(EXACT, [f"initial.theory={theory}", f"numerics.dr={dr}"])
    state, _ = build(scene)
    P, nf = state.particles, state.n_fluid
    return scene, state, P.x[:nf], P.y[:nf], cell_stretch(scene, P.m[:nf])


@pytest.mark.parametrize("theory", ["grimshaw", "euler"])
@pytest.mark.parametrize("dr", [0.0125, 0.01, 0.008])
def test_the_particles_surface_is_the_theorys_whatever_a_over_dr(theory, dr):
    """The surface read from the particles at t = 0 (isph.surface) is the theory's to 0.1 % of a
    over the crest (measured 0.03 % at dr = 0.01 m); a lattice cut at the surface misses it by up to
    dr/2, 6.7 % of a at dr = 0.008 m (a/dr = 7.5)."""
    scene, state, x, y, stretch = laid_wave(theory, dr)
    stations = np.arange(0.5, 1.5, dr) + dr / 2
    eta = surface_height(x, y, stations, dr, state.h, state.kernel,
                         particle_volume(scene.porous, x, y, dr, stretch)) - scene.water.level
    a = scene.initial.amplitude
    assert np.abs(eta - reference_wave(scene)[0](stations, 0.0)).max() < 1e-3 * a


def test_each_column_keeps_its_particles_and_holds_the_waves_volume():
    """The stretch is within 1 ± 1/(2n) for a column of n cells, the particles are as many as the
    lattice's, and their volumes add up to the water under the wave, d L + ∫η dx, to the midpoint
    rule's O(dr²) (measured 4e-8 of it; a lattice cut at the surface is off by up to dr²/2 a column)."""
    scene, _, x, y, stretch = laid_wave("grimshaw", 0.008)
    wave = reference_wave(scene)[0]
    dr, L, d = 0.008, scene.tank.length, scene.water.level
    columns = np.round(x / dr - 0.5).astype(int)
    n = np.bincount(columns)[columns]
    assert np.all(np.abs(stretch - 1.0) <= 0.5 / n + 1e-12)
    fine = np.linspace(0.0, L, 400001)
    water = d * L + np.trapezoid(wave(fine, 0.0), fine)
    assert np.sum(stretch) * dr * dr == pytest.approx(water, rel=1e-6)
    centres = (np.arange(round(L / dr)) + 0.5) * dr
    assert x.size == np.sum(np.ceil((d + wave(centres, 0.0)) / dr - 0.5))  # the lattice's count


def test_over_a_sloping_bed_each_column_starts_on_the_bed():
    """On the still beach (1:19.85) the lowest particle of every column over the slope stands half
    its own spacing above the bed under it (on the lattice it stood 0 to dr above it), and the
    particles' volumes add up to the water's area to 1e-3 (measured 5e-4: the columns at the
    shoreline under dr/2 deep hold no particle)."""
    scene = load_scene("data/scenes/still_beach.toml")
    state, _ = build(scene)
    P, nf, dr = state.particles, state.n_fluid, scene.numerics.dr
    x, y = P.x[:nf], P.y[:nf]
    stretch = cell_stretch(scene, P.m[:nf])
    (x0, y0), (x1, y1) = scene.solids[0].bed
    slope = np.unique(x[x > x0])
    lowest = [np.flatnonzero(x == c)[np.argmin(y[x == c])] for c in slope]
    bed = y0 + (x[lowest] - x0) * (y1 - y0) / (x1 - x0)
    assert np.allclose(y[lowest] - bed, 0.5 * stretch[lowest] * dr, atol=1e-12)
    area = shapely.box(0.0, 0.0, scene.tank.length, scene.water.level).intersection(open_tank(scene)).area
    assert np.sum(stretch) * dr * dr == pytest.approx(area, rel=1e-3)
