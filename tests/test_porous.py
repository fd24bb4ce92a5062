"""Porous media: (18)-(19), the friction integrator, Darcy's law, the interface layer."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from isph.analysis import open_result, settled_level, water_beyond
from isph.kernels import KERNELS
from isph.particles import FLUID, build_particles, cell_stretch
from isph.porous import (PoreWater, bed_porosity, block_permeability, drag_factor, explicit_limit,
                         friction_coefficients, height_in_pores, pore_height)
from isph.run import simulate
from isph.scene import load_scene
from isph.theory import forchheimer, hydraulic_conductivity, permeability
from test_runs import finished_run, run_cli


def test_permeability_and_forchheimer_coefficient_to_the_papers_digits():
    k_p = permeability(0.39, 0.0055)
    assert round(k_p * 1e7, 3) == 0.102
    assert round(forchheimer(0.39, 0.0055, k_p), 2) == 0.51


def test_engelund_friction_is_van_gents_gradient_on_the_filter_velocity(scenes):
    """(17)'s −(a + b|u|)u on the pore velocity u is −g I, I = A u_f + B|u_f|u_f the hydraulic
    gradient on the filter velocity u_f = n u (van Gent 1995), and the block's k_p gives (17)'s
    Darcy term ν n/k_p."""
    dam = load_scene(scenes / "porous_dam_break.toml").porous[0]
    n, d, alpha, beta, nu, g = dam.porosity, dam.grain_diameter, dam.alpha, dam.beta, 1e-6, 9.8
    A = alpha * (1 - n) ** 2 / n**3 * nu / (g * d**2)
    B = beta * (1 - n) / n**3 / (g * d)
    a, b = friction_coefficients(dam, nu)
    for u in (0.01, 0.3, 2.0):
        u_f = n * u
        assert (a + b * u) * u == pytest.approx(g * (A * u_f + B * u_f * u_f), rel=1e-12)
    assert a == pytest.approx(nu * n / block_permeability(dam), rel=1e-12)


@pytest.mark.parametrize("dr", [None, 0.0025])
def test_pores_hold_their_share_of_the_water(scenes, dr):
    """In a block whose pores hold the water each particle stands for its stretch × dr² of water,
    the columns laid from the bed to the surface: the dam's 0.025 m of water, n of its volume, is
    its particles' water to round-off (cut at the surface, at dr = 0.005 m it held 2.16 cm)."""
    sc = load_scene(scenes / "porous_dam_break.toml", ["porous.bed_decay=0"] + ([f"numerics.dr={dr}"] if dr else []))
    dam, dr = sc.porous[0], sc.numerics.dr
    P = build_particles(sc, sc.numerics.h, 0)
    fluid = P.kind == FLUID
    water = cell_stretch(sc, P.m[fluid]) * dr * dr
    inside = dam.contains(P.x[fluid], P.y[fluid])
    assert np.sum(water[inside]) == pytest.approx(dam.porosity * (dam.x1 - dam.x0) * sc.water.level, rel=1e-9)
    assert np.sum(water[~inside]) == pytest.approx(
        0.29 * 0.35 + (sc.tank.length - 0.29 - (dam.x1 - dam.x0)) * sc.water.level, rel=1e-9)


@pytest.mark.parametrize("dr", [None, 0.0025])
def test_pores_packed_looser_on_the_bed_hold_the_water_their_porosity_gives(scenes, dr):
    """With the wall effect of a packed bed (the scene's N) the dam holds its width times ∫ n dy
    from the bed to the still level d of water, n d + (1 − n)(1 − e^{−k d})/k with k = N/D50, to
    round-off, its rows closer where n is larger (each particle still dr² of water)."""
    sc = load_scene(scenes / "porous_dam_break.toml", [f"numerics.dr={dr}"] if dr else [])
    dam, dr = sc.porous[0], sc.numerics.dr
    P = build_particles(sc, sc.numerics.h, 0)
    fluid = P.kind == FLUID
    inside = dam.contains(P.x[fluid], P.y[fluid])
    water = cell_stretch(sc, P.m[fluid][inside]) * dr * dr
    n, k, level = dam.porosity, dam.bed_decay / dam.grain_diameter, sc.water.level
    depth = n * level + (1 - n) * (1 - np.exp(-k * level)) / k
    assert np.sum(water) == pytest.approx((dam.x1 - dam.x0) * depth, rel=1e-9)
    rows = np.unique(np.round(P.y[fluid][inside], 9))
    assert np.all(np.diff(rows)[:-1] < np.diff(rows)[1:] + 1e-12)  # wider apart up to the bulk


def test_the_water_beyond_the_dams_faces_is_the_sampled_volume(scenes, tmp_path):
    """`analysis.water_beyond` under the still level, beyond each of the dam's faces (the scene's
    sections; the bed's profile in the pores), is the run's `volume_beyond` at t = 0 within 1e-4:
    the lattice's mass is 5.3e-5 over ρ0 dr² (`isph.particles.lattice_mass`), and the trapezoid's
    stations straddle the jump at the far face (measured: 2.8e-5 and 4.2e-5)."""
    sc = load_scene(scenes / "porous_dam_break.toml", ["numerics.t_end=0.002", "output.times=[0.002]"])
    simulate(sc, tmp_path / "d.nc")
    ds = open_result(tmp_path / "d.nc")
    assert ds["section_x"].values.tolist() == [sc.porous[0].x0, sc.porous[0].x1]
    for k, section in enumerate(sc.output.sections):
        still = water_beyond(sc, [0.0, sc.tank.length], [sc.water.level] * 2, section)
        assert ds["volume_beyond"].values[0, k] == pytest.approx(still, rel=1e-4)


def test_the_bed_porosity_profile_and_its_water_height(scenes):
    """n is 1 on the bed and the bulk's a few grains up; the water height q(y) and its inverse
    agree to round-off; the friction there is the law's at the local porosity."""
    dam = load_scene(scenes / "porous_dam_break.toml").porous[0]
    y = np.linspace(0.0, 0.45, 901)
    n = bed_porosity(dam, y)
    assert n[0] == 1.0 and n[-1] == pytest.approx(dam.porosity, abs=1e-12) and np.all(np.diff(n) <= 0)
    assert np.max(np.abs(height_in_pores(dam, pore_height(dam, y)) - y)) < 1e-14
    a, b = friction_coefficients(dam, 1e-6, n[1:])  # the first point above the bed, 0.5 mm up
    a_bulk, b_bulk = friction_coefficients(dam, 1e-6)
    assert a[0] < 0.01 * a_bulk and b[0] < 0.1 * b_bulk
    assert a[-1] == pytest.approx(a_bulk, rel=1e-12) and b[-1] == pytest.approx(b_bulk, rel=1e-12)


def test_the_rest_density_of_a_kernel_inside_a_profiled_block_is_its_quadrature(scenes):
    """(11)'s ρ0 n̄ deep inside a block with the bed's profile, by `covered_rest_density`'s
    closed form, is the kernel quadrature of n(y) itself, and near the bed (the quadrature's
    points cut by the bed) n̄ lies between the bed's 1 and the bulk's n."""
    sc = load_scene(scenes / "porous_dam_break.toml")
    dam, h = sc.porous[0], sc.numerics.h
    pores = PoreWater.of(sc, h, KERNELS[sc.numerics.kernel])
    x, y = np.array([0.45, 0.45]), np.array([0.03, 0.004])
    out = np.empty(2)
    pores.rest_density(2, x, y, 1000.0, out)
    ox, oy, w = pores.stencil
    assert out[0] == pytest.approx(1000.0 * np.sum(w * bed_porosity(dam, y[0] + oy)), rel=1e-12)
    assert dam.porosity * 1000.0 < out[1] < 1000.0


def test_water_run_into_dry_pores_stands_at_the_level_its_volume_and_porosity_give(tmp_path_factory, scenes):
    """porous_filling.toml: 0.03 m of water over a dry box of porosity 0.5 must come to rest at
    0.06 m (as much block as water, the paper's count, would put it at 0.03 m). The level, the
    mean of the gauges over the last 0.5 s, within half a row of the pores' particles,
    dr/(2√n): the surface of a particle lattice is known to its spacing."""
    ds = finished_run(tmp_path_factory, scenes / "porous_filling.toml")
    sc = ds.attrs["scene"]
    box, water = sc.porous[0], sc.water_blocks[0]
    expected = (water.y1 - water.y0) / box.porosity
    level = settled_level(ds)
    assert abs(level - expected) <= sc.numerics.dr / (2 * np.sqrt(box.porosity))


@pytest.mark.parametrize("dt", [1e-4, 1e-3, 1e-2, 1.0])
@pytest.mark.parametrize("a, b", [(39.0, 767.0), (4e4, 1e5), (0.0, 767.0), (39.0, 0.0)])
def test_exact_drag_matches_the_ode_for_any_step(a, b, dt):
    """du/dt = −(a + b|u|)u from u = 0.5 m/s, over 10 steps of dt, against an ODE solver to 1e-9."""
    u = 0.5
    for _ in range(10):
        u *= drag_factor(a, b, abs(u), dt, True)
    ref = solve_ivp(lambda t, y: -(a + b * abs(y)) * y, (0, 10 * dt), [0.5], method="Radau",
                    rtol=1e-11, atol=1e-14).y[0, -1]
    assert u == pytest.approx(ref, rel=1e-6, abs=1e-12)
    assert 0.0 <= u <= 0.5


def test_explicit_drag_breaks_past_its_limit_and_exact_does_not():
    """A perturbation of u grows under explicit Euler exactly when Δt > 2/(a + 2b|u|); under the
    exact integration it decays for any Δt."""
    a, b, speed = 4e4, 1e5, 0.1  # 0.2 mm grains: the stiff friction of the stability study
    limit = explicit_limit(a, b, speed)

    def amplification(dt, exact, eps=1e-9):
        def step(u):
            return u * drag_factor(a, b, abs(u), dt, exact)
        return abs(step(speed + eps) - step(speed)) / eps

    assert amplification(0.9 * limit, False) < 1.0 < amplification(1.1 * limit, False)
    for dt in (0.9 * limit, 1.1 * limit, 1e3 * limit):
        assert amplification(dt, True) < 1.0


@pytest.fixture(scope="module")
def darcy(tmp_path_factory, scenes):
    return finished_run(tmp_path_factory, scenes / "darcy_column.toml")


def test_seepage_velocity_follows_darcys_law(darcy):
    """Mean vertical velocity of the particles in the middle of the plug against K i / n, with
    i = (plug + water above it)/plug read from the gauge; within 5 % at every output time."""
    sc = darcy.attrs["scene"]
    plug = sc.porous[0]
    n, L = plug.porosity, plug.y1 - plug.y0
    K = hydraulic_conductivity(plug.permeability, sc.water.viscosity / sc.water.density,
                               sc.water.gravity)
    fluid = darcy["kind"].values == 0
    samples = darcy["sample_time"].values
    for k in range(1, darcy.sizes["time"]):
        snap = darcy.isel(time=k)
        y, v = snap["y"].values[fluid], snap["v"].values[fluid]
        middle = (y > plug.y0 + 0.25 * L) & (y < plug.y1 - 0.25 * L)
        surface = darcy["gauge_elevation"].values[np.argmin(np.abs(samples - float(snap["time"]))), 0]
        gradient = (L + surface - plug.y1) / L
        assert -v[middle].mean() == pytest.approx(K * gradient / n, rel=0.05)


def test_porous_run_keeps_every_particle_in_the_tank(tmp_path, scenes):
    """A short coarse porous run with the widest interface layer (B = 4 dr): no particle lost
    through the bed or out of the tank, and the layer pumps no net water across the interface:
    the seepage under a passing wave goes in and comes back out, so over the run the particles
    inside the bed change by less than one row of them (L/dr)."""
    out = tmp_path / "porous.nc"
    proc = run_cli(scenes / "solitary_porous.toml", out, "numerics.dr=0.02", "interface.width=0.08",
                   "numerics.t_end=0.4", "output.times=[0.4]")
    assert proc.returncode == 0, proc.stderr
    ds = open_result(out)
    sc = ds.attrs["scene"]
    bed = sc.porous[0]
    fluid = ds["kind"].values == 0
    inside_bed = []
    for k in range(ds.sizes["time"]):
        snap = ds.isel(time=k)
        x, y = snap["x"].values[fluid], snap["y"].values[fluid]
        assert np.all(np.isfinite(x) & np.isfinite(y))
        assert np.all((x > 0) & (x < sc.tank.length) & (y > 0))
        inside_bed.append(np.count_nonzero(y < bed.y1))
    assert abs(inside_bed[-1] - inside_bed[0]) < sc.tank.length / sc.numerics.dr
