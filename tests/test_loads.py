"""The water's force on the solids (isph.loads), sampled as solid_force_x and solid_force_y."""

import numpy as np
import pytest

from isph.analysis import describe, open_result
from isph.build import build
from isph.loads import Loads
from isph.run import simulate
from isph.scene import parse_scene

RHO, G, D = 1000.0, 9.81, 0.2
STEP = {"x0": 0.7, "x1": 1.0, "y0": 0.0, "y1": 0.1}  # against the right wall: its left face and top wetted
BLOCK = {"x0": 0.3, "x1": 0.4, "y0": 0.0, "y1": 0.06}  # in the middle: both sides wetted
PIER = {"x0": 0.0, "x1": 0.1, "y0": 0.0, "y1": 0.3}  # against the left wall, standing out of the water
BEACH = {"bed": [[0.3, 0.0], [0.9, 0.15], [1.0, 0.15]]}


def scene(solids, dr=0.02, t_end=0.5):
    return parse_scene({"tank": {"length": 1.0, "height": 0.4}, "water": {"level": D}, "solids": solids,
                        "numerics": {"dr": dr, "t_end": t_end}, "output": {"times": [t_end]}})


@pytest.mark.parametrize("solids", [[STEP, BLOCK, PIER], [BEACH]])
def test_the_faces_the_wall_particles_stand_for_are_the_wetted_faces_whole(solids):
    """Σ A_i = ∮ n ds over the faces the water touches, exactly: each face's length along its
    normal, the faces against the bed and the tank's walls left out."""
    sc = scene(solids)
    state, _ = build(sc)
    loads = Loads.of(sc, state.particles)
    wetted = {id(STEP): [-0.1, 0.3], id(BLOCK): [0.0, 0.1], id(PIER): [0.3, 0.1], id(BEACH): [-0.15, 0.7]}
    for k, solid in enumerate(solids):
        assert np.allclose(loads.solids[k].area.sum(axis=0), wetted[id(solid)], atol=1e-12)


def test_still_water_pushes_each_solid_with_its_hydrostatic_force(tmp_path):
    """Over 0.5 s of still water the step against the right wall takes ρ g (d h − h²/2) on its face
    and ρ g (d − h) w down on its top, the block in the middle the same down and nothing sideways,
    the pier against the left wall, out of the water, ρ g d²/2 on its face and nothing on its dry
    top. Within 1 % of ρ g d², 2 % of the push ρ g d²/2 on a wall as deep as the water: the still
    tank's bed pressure is held to 2 % (issue 15). Without carrying each wall particle's pressure
    the dr/2 to its face, the step's top would be ρ g (dr/2) w = 29 N, 7.5 % of ρ g d², off; with
    the pier's dry wall particles at the surface's pressure, its face 10 N, 2.5 %. (The pier takes
    3 N, 0.8 %, too little at dr = 0.02 m: its wall particle at the waterline is free surface and
    counts as dry.) NaN at t = 0, before the first pressure solve."""
    simulate(scene([STEP, BLOCK, PIER]), tmp_path / "s.nc")
    ds = open_result(tmp_path / "s.nc")
    fx, fy = ds["solid_force_x"].values, ds["solid_force_y"].values
    assert fx.shape == (ds.sizes["sample"], 3) and np.all(np.isnan(fx[0])) and np.all(np.isnan(fy[0]))
    late = ds["sample_time"].values >= 0.25
    expected_x = [RHO * G * (D * 0.1 - 0.1 ** 2 / 2), 0.0, -RHO * G * D ** 2 / 2]
    expected_y = [-RHO * G * (D - 0.1) * 0.3, -RHO * G * (D - 0.06) * 0.1, 0.0]
    tolerance = 0.01 * RHO * G * D ** 2
    assert np.all(np.abs(fx[late] - expected_x) < tolerance)
    assert np.all(np.abs(fy[late] - expected_y) < tolerance)
    t, k = ds["sample_time"].values, int(np.nanargmax(np.abs(fx[:, 2])))  # `isph info` says the pier's largest
    assert f"solid 2: largest F_x {fx[k, 2]:.1f} N/m at t = {t[k]:.2f} s" in describe(tmp_path / "s.nc")


def test_a_scene_without_solids_samples_no_forces(tmp_path):
    simulate(scene([], t_end=0.02), tmp_path / "s.nc")
    ds = open_result(tmp_path / "s.nc")
    assert ds.sizes["solid"] == 0 and ds["solid_force_x"].shape == (ds.sizes["sample"], 0)
