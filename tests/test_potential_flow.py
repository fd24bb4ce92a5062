"""The potential-flow solver (`isph.potential_flow`): the Euler equations' own solitary wave, an
exact solution it knows nothing of, travels unchanged at its own speed; mass and energy are kept;
the paper's start is (26)'s velocity; scenes it cannot hold are refused."""

from pathlib import Path

import numpy as np
import pytest

from isph.cli import main
from isph.euler_wave import euler_celerity, euler_elevation, euler_surface_potential
from isph.potential_flow import Laplace, Tank, crest, elevation_at, energy, evolve, surface_potential, wall_pushes
from isph.theory import solitary_elevation

ROOT = Path(__file__).resolve().parent.parent
A, D, G = 0.06, 0.2, 9.8  # the paper's wave


def test_the_euler_wave_keeps_its_height_and_speed():
    """a/d = 0.3 over 0.2 s on a coarse grid (128 points over 3 m, 9 levels, Δt = 5 ms): measured
    5e-5 of its height and 3e-4 of its speed; the bars are a tenth of the 1 % that the convergence
    page tells apart."""
    tank = Tank(3.0, D, G, 128, 9)
    eta = euler_elevation(tank.x, 0.0, A, D, 1.0, G)
    phi = euler_surface_potential(tank.x, A, D, 1.0, G)
    laplace = Laplace(tank)
    start = energy(laplace, eta, phi)
    samples = []
    for t, e, p in evolve(laplace, eta, phi, 0.005, 0.2, 10):
        samples.append((t, *crest(tank, e, 0.01), np.sum(e)))
    t, height, position, volume = np.array(samples).T
    assert np.abs(height / height[0] - 1.0).max() < 1e-3
    assert np.polyfit(t, position, 1)[0] == pytest.approx(euler_celerity(A, D, G), rel=1e-3)
    assert volume[-1] == pytest.approx(volume[0], rel=1e-7)  # ∫η dx: 6e-9 measured
    assert energy(laplace, e, p) == pytest.approx(start, rel=1e-6)  # 1e-8 measured


def test_the_papers_start_is_its_velocity_integrated():
    """φ̃_x = u = η √(g/d) of (26) away from the walls, where the mirrored series has its kink
    (u ≠ 0 at a wall): 1.4e-6 of the crest's u measured on 512 points."""
    tank = Tank(4.0, D, G, 512, 9)
    u = solitary_elevation(tank.x, 0.0, A, D, 1.0, G) * np.sqrt(G / D)
    phi_x = Laplace(tank).derivatives(surface_potential(tank, u))[0]
    inside = slice(50, -50)
    assert np.abs(phi_x[inside] - u[inside]).max() < 1e-4 * u.max()
    assert surface_potential(tank, np.ones(tank.points)) == pytest.approx(tank.x, abs=1e-12)


def test_the_series_interpolates_and_the_crest_of_25_is_its_amplitude():
    tank = Tank(4.0, D, G, 400, 9)
    eta = solitary_elevation(tank.x, 0.0, A, D, 1.3, G)
    assert elevation_at(tank, eta, tank.x) == pytest.approx(eta, abs=1e-12)
    between = (tank.x[:-1] + 0.3 * np.diff(tank.x))[50:-50]  # away from the walls, where (25) is cut with a slope
    assert elevation_at(tank, eta, between) == pytest.approx(solitary_elevation(between, 0.0, A, D, 1.3, G), abs=1e-9)
    height, position = crest(tank, eta, 0.01)
    assert height == pytest.approx(A, rel=1e-6) and position == pytest.approx(1.3, abs=1e-6)


@pytest.mark.parametrize("scene, sets, key", [
    ("solitary_porous.toml", [], "porous"),
    ("solitary_exact.toml", [], "initial.theory"),
    ("still_tank.toml", [], "initial.kind"),
    ("solitary_rigid.toml", ["paddle.motion=goring", "paddle.height=0.06"], "paddle.motion"),
    ("solitary_rigid.toml", ["initial.depth=0.1"], "initial.depth"),
])
def test_scenes_it_cannot_hold_are_refused(tmp_path, capsys, scene, sets, key):
    out = tmp_path / "flow.nc"
    argv = ["potential-flow", str(ROOT / "data" / "scenes" / scene), "-o", str(out)]
    assert main(argv + [f"--set={s}" for s in sets]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"error: {key}") and "\n" not in err
    assert not out.exists()


@pytest.mark.parametrize("mode", [1, 3, 8])
def test_the_walls_take_the_still_waters_push_and_a_standing_waves(mode):
    """At rest each wall takes ρ g d²/2 to round-off; under a standing wave η = A cos(kx) at the
    moment it stands still (φ = 0) the linear theory's ρ g d²/2 + ρ g A cos(k x_w) tanh(kd)/k, to
    2e-3 of that wave's part: the second-order terms are k A of it, 1.3e-3 at the eighth mode
    (measured 2e-4, 1.5e-5 and 1.26e-3 at modes 1, 3, 8)."""
    tank = Tank(2.0, D, G, 250, 13)
    laplace, x, rho = Laplace(tank), tank.x, 1000.0
    still = rho * G * D**2 / 2
    assert wall_pushes(laplace, 0.0 * x, 0.0 * x, rho) == pytest.approx([still, still], rel=1e-12)
    k, amplitude = mode * np.pi / tank.length, 1e-4
    wave = rho * G * amplitude * np.tanh(k * D) / k
    push = wall_pushes(laplace, amplitude * np.cos(k * x), 0.0 * x, rho)
    assert np.all(np.abs(push - (still + wave * np.cos(k * np.array([0.0, tank.length])))) < 2e-3 * wave)


def test_a_short_flow_file(tmp_path):
    """The file `isph potential-flow` writes: crest samples at the scene's interval, η at its
    output times, the volume kept."""
    out = tmp_path / "flow.nc"
    sets = ["numerics.t_end=0.15", "output.times=[0.05, 0.15]", "tank.length=3.0"]  # into the window: a fit
    assert main(["potential-flow", str(ROOT / "data/scenes/solitary_rigid.toml"), "-o", str(out)]
                + [f"--set={s}" for s in sets]) == 0
    from isph.analysis import crest_validation, open_result

    flow = open_result(out)
    assert flow.sample_time.values == pytest.approx(np.arange(16) * 0.01)
    assert flow.time.values == pytest.approx([0.05, 0.15]) and flow.eta.shape == (2, flow.x.size)
    assert np.ptp(flow.volume.values) < 1e-7 * flow.volume.values[0]  # 2e-9 measured: the solve's tolerance
    assert abs(flow.attrs["energy_change"]) < 1e-6
    assert flow.wall_push.shape == (16, 2) and flow.wall_push.attrs["units"] == "N m-1"
    assert crest_validation(flow)["initial_height_ratio"] == pytest.approx(1.0, abs=1e-6)
    assert not list(tmp_path.glob("*.partial"))


def test_a_flow_that_blows_up_stops_with_when_and_where(tmp_path, capsys, monkeypatch):
    import isph.potential_flow as flow

    monkeypatch.setattr(flow, "step", lambda laplace, eta, phi, dt: (np.where(eta > 0.05, np.nan, eta), phi))
    out = tmp_path / "flow.nc"
    sets = ["numerics.t_end=0.05", "output.times=[0.05]"]
    assert main(["potential-flow", str(ROOT / "data/scenes/solitary_rigid.toml"), "-o", str(out)]
                + [f"--set={s}" for s in sets]) == 3
    err = capsys.readouterr().err.strip()
    assert err.startswith("unstable: non-finite surface at t = 0.002 s, x = 0.820 m")  # where η > 0.05 m first and "\n" not in err
    assert not out.exists() and not list(tmp_path.glob("*"))
