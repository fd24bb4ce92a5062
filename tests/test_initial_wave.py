"""The initial wave as the particles lay it (isph.particles: each column stretched to the surface)."""

import numpy as np
import pytest

from isph.analysis import reference_wave
from isph.build import build
from isph.particles import lattice_mass
from isph.porous import particle_volume
from isph.scene import load_scene
from isph.surface import surface_height

EXACT = "data/scenes/solitary_exact.toml"


def laid_wave(theory, dr):
    scene = load_scene(EXACT, [f"initial.theory={theory}", f"numerics.dr={dr}"])
    state, _ = build(scene)
    P, nf = state.particles, state.n_fluid
    stretch = P.m[:nf] / lattice_mass(scene.water.density, dr, state.h, state.kernel)
    return scene, state, P.x[:nf], P.y[:nf], stretch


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
    lattice = load_scene(EXACT, ["numerics.dr=0.008"])
    dr, L, d = 0.008, scene.tank.length, scene.water.level
    columns = np.round(x / dr - 0.5).astype(int)
    n = np.bincount(columns)[columns]
    assert np.all(np.abs(stretch - 1.0) <= 0.5 / n + 1e-12)
    fine = np.linspace(0.0, L, 400001)
    water = d * L + np.trapezoid(reference_wave(lattice)[0](fine, 0.0), fine)
    assert np.sum(stretch) * dr * dr == pytest.approx(water, rel=1e-6)
    centres = (np.arange(round(L / dr)) + 0.5) * dr
    assert x.size == np.sum(np.ceil((d + reference_wave(lattice)[0](centres, 0.0)) / dr - 0.5))  # the lattice's count
