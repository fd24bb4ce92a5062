"""Whole runs through the command line: the hydrostatic tank, a coarse solitary wave, the output
file's layout, and a run that goes unstable."""

import json
import subprocess
import sys
import time

import netCDF4
import numba
import numpy as np
import pytest
import xarray

from isph.analysis import bed_pressure, describe, open_result, rigid_validation
from isph.theory import solitary_celerity


def cli_args(scene, out, *overrides):
    """`isph run scene -o out --set o ...` as an argument list."""
    return [sys.executable, "-m", "isph.cli", "run", str(scene), "-o", str(out)] + [
        a for o in overrides for a in ("--set", o)]


def run_cli(scene, out, *overrides):
    return subprocess.run(cli_args(scene, out, *overrides), capture_output=True, text=True)


def finished_run(tmp_path_factory, scene, *overrides):
    """Run ``scene`` into a fresh temporary file, require exit status 0, and open the result."""
    out = tmp_path_factory.mktemp(scene.stem) / f"{scene.stem}.nc"
    proc = run_cli(scene, out, *overrides)
    assert proc.returncode == 0, proc.stderr
    return open_result(out)


@pytest.fixture(scope="module")
def still(tmp_path_factory, scenes):
    return finished_run(tmp_path_factory, scenes / "still_tank.toml")


@pytest.fixture(scope="module")
def coarse_wave(tmp_path_factory, scenes):
    return finished_run(tmp_path_factory, scenes / "solitary_rigid.toml", "numerics.dr=0.02", "numerics.shifting=false")


def test_hydrostatic_tank_keeps_its_particles_in_the_tank(still):
    last = still.isel(time=-1)
    fluid = still["kind"].values == 0
    L, H = still.attrs["scene"].tank.length, still.attrs["scene"].tank.height
    x, y = last["x"].values[fluid], last["y"].values[fluid]
    assert np.all((x > 0) & (x < L) & (y > 0) & (y < H))
    assert float(last["time"]) == pytest.approx(1.0)


def test_hydrostatic_bed_pressure_within_2_percent(still):
    """Issue 2's bar; measured 1959 Pa against ρ g d = 1960 Pa after 1 s. The bed pressure is the
    mean over the middle 80 % of the bed. With the paper's p = 0 on the surface particles it would
    be ρ0 g (d − dr/2) = 1911 Pa, outside the bar (isph.build.surface_pressure)."""
    sc = still.attrs["scene"]
    expected = sc.water.density * sc.water.gravity * sc.water.level
    assert bed_pressure(still, 1.0) == pytest.approx(expected, rel=0.02)


def test_nothing_crosses_the_sections_of_still_water(still):
    """The water beyond each of the still tank's sections holds d (L − x) at every sample, to
    within 0.1 % of the tank's water d L, a tenth of the 1 % volume bar (issue 15): the sections
    cut water_volume's sum at x, which moves by 0.024 % over the run and they by 0.018 % (dr =
    0.01 m, measured)."""
    sc = still.attrs["scene"]
    beyond = still["volume_beyond"].values
    assert np.array_equal(still["section_x"].values, sc.output.sections) and beyond.shape == (still.sizes["sample"], 3)
    d, L = sc.water.level, sc.tank.length
    assert np.all(np.abs(beyond - d * (L - np.array(sc.output.sections))) <= 1e-3 * d * L)
    assert f"past x = 0.5 m by t = {sc.numerics.t_end:.2f} s: {beyond[-1, 1] - beyond[0, 1]:.5f} m²" in describe(still.encoding["source"])


def test_still_water_pushes_each_side_wall_with_its_weight(still):
    """The still tank's water pushes its left and right walls with ρ g d²/2 over the last half
    second, within the bed pressure's 2 % bar (issue 15); NaN at t = 0, before a pressure solve."""
    sc = still.attrs["scene"]
    push, late = still["wall_push"].values, still["sample_time"].values >= 0.5
    assert push.shape == (still.sizes["sample"], 2) and np.all(np.isnan(push[0]))
    weight = 0.5 * sc.water.density * sc.water.gravity * sc.water.level ** 2
    assert np.all(np.abs(push[late] / weight - 1.0) < 0.02)


def test_pressure_probes_read_the_hydrostatic_pressure(still):
    """The still tank's probes (on the bed, in the water, on the left wall's face) read
    ρ g (d − y) within the bed pressure's 2 % bar over the last half second; the probe in the air
    is dry (NaN) at every sample."""
    sc = still.attrs["scene"]
    late = still["sample_time"].values >= 0.5
    for k, (x, y) in enumerate(sc.output.probes):
        assert float(still["probe_x"][k]) == x and float(still["probe_y"][k]) == y
        reading = still["probe_pressure"].values[late, k]
        if y > sc.water.level:
            assert np.all(np.isnan(still["probe_pressure"].values[:, k]))
        else:
            expected = sc.water.density * sc.water.gravity * (sc.water.level - y)
            assert np.all(np.abs(reading - expected) <= 0.02 * sc.water.density * sc.water.gravity * sc.water.level), k


def test_hydrostatic_speeds_below_1_percent_of_shallow_water_speed(still):
    """Issue 2's bar, 1 % of √(g d) = 14 mm/s; measured 2.3 mm/s after 1 s (the peak, 12.3 mm/s, is
    at 0.01 s, as the surface rows settle from the lattice). With the symmetric gradient: 0.21 m/s."""
    sc = still.attrs["scene"]
    last = still.isel(time=-1)
    fluid = still["kind"].values == 0
    speed = np.hypot(last["u"].values[fluid], last["v"].values[fluid])
    assert speed.max() < 0.01 * np.sqrt(sc.water.gravity * sc.water.level)


def test_coarse_solitary_wave_celerity(coarse_wave):
    """At dr = 0.02 m (10 particles over the depth) the method's crest still moves at c = √(g(d+a))
    within the 2 % bar of the dr = 0.01 m validation. Without shifting: the shift slows the wave (the
    convergence page), at this spacing past the bar, and the scene, which shifts, is held to it at
    its own spacing (`tests/test_figures_data.py`, on the workflow's run)."""
    v = rigid_validation(coarse_wave)
    assert v["celerity"] == pytest.approx(solitary_celerity(0.06, 0.2, 9.8), rel=0.02)


def test_output_layout_and_provenance(coarse_wave, tmp_path):
    ds = coarse_wave
    at = ds.attrs
    assert at["Conventions"].startswith("CF-") and at["featureType"] == "trajectory"
    assert at["status"] == "complete"
    for key in ("history", "source", "date_created", "git_commit", "git_dirty", "versions"):
        assert key in at
    made_by = json.loads(at["versions"])
    assert made_by["numba"] == numba.__version__
    assert made_by["xarray"] == xarray.__version__  # read from its metadata, not imported: the same
    assert ds["trajectory"].attrs["cf_role"] == "trajectory_id"
    assert ds["x"].dims == ("trajectory", "time")
    for name, var in ds.variables.items():
        assert "units" in var.attrs and "long_name" in var.attrs, name
    times = ds["time"].values
    assert times[0] == 0.0 and np.allclose(times[1:], ds.attrs["scene"].output.times)
    assert ds.attrs["scene"].numerics.dr == 0.02
    assert np.all(ds["ppe_residual"].values <= ds.attrs["scene"].numerics.tolerance * 1.0001)
    assert ds.sizes["step"] == at["steps"]


def test_unstable_run_stops_loudly_and_keeps_its_file(tmp_path, scenes):
    """A speed bound far below the wave's speed must stop the run at once, exit 3, file marked."""
    out = tmp_path / "bad.nc"
    proc = run_cli(scenes / "solitary_rigid.toml", out, "numerics.dr=0.02", "numerics.max_speed=0.1")
    assert proc.returncode == 3
    assert "above the bound" in proc.stderr and proc.stderr.count("\n") == 1
    with netCDF4.Dataset(out) as ds:
        assert ds.status == "failed" and "step" in ds.failure
        assert ds.dimensions["time"].size == 1  # the initial fields were written


def test_a_run_whose_water_loses_its_volume_stops_naming_the_bound(tmp_path, scenes):
    """At C = 1 on the rigid case (dr = 0.02 m, Δt up to 0.02 s) the first steps squeeze the water
    by some 9 %, measured: the run stops at the first sample past numerics.max_volume_change (5 %),
    exit 3, one line, the file marked and holding the sample that crossed it."""
    out = tmp_path / "squeezed.nc"
    proc = run_cli(scenes / "solitary_rigid.toml", out, "numerics.dr=0.02", "numerics.dt=0", "numerics.dt_max=0.05",
                   "numerics.courant=1.0")
    assert proc.returncode == 3
    assert "the water's volume has changed by" in proc.stderr and "numerics.max_volume_change" in proc.stderr
    assert proc.stderr.count("\n") == 1
    ds = open_result(out)
    assert ds.attrs["status"] == "failed"
    volume = ds["water_volume"].values
    assert abs(volume[-1] / volume[0] - 1) > 0.05 and np.all(np.abs(volume[:-1] / volume[0] - 1) <= 0.05)


def test_two_runs_give_identical_data(tmp_path, scenes):
    outs = [tmp_path / f"run{k}.nc" for k in (1, 2)]
    for out in outs:
        proc = run_cli(scenes / "solitary_rigid.toml", out, "numerics.dr=0.02", "numerics.t_end=0.05",
                       "output.times=[0.05]")
        assert proc.returncode == 0, proc.stderr
    a, b = (open_result(o) for o in outs)
    for name in ("x", "y", "u", "v", "p", "rho", "crest_height", "ppe_iterations"):
        assert np.array_equal(a[name].values, b[name].values), name


def test_killed_run_resumes_to_the_same_data(tmp_path, scenes):
    """SIGKILL a run after its second checkpoint; `--resume` must end with the unbroken run's data,
    bit for bit (the checkpoint holds the whole loop: particles, warm start, AMG hierarchy)."""
    sets = ["numerics.dr=0.02", "numerics.t_end=0.4", "output.times=[0.2, 0.4]", "output.interval=0.05"]
    whole, killed = tmp_path / "whole.nc", tmp_path / "killed.nc"
    assert run_cli(scenes / "solitary_rigid.toml", whole, *sets).returncode == 0
    args = cli_args(scenes / "solitary_rigid.toml", killed, *sets) + ["--checkpoint-every", "0"]
    ckpt = killed.with_name(killed.name + ".checkpoint")
    proc = subprocess.Popen(args, stderr=subprocess.PIPE)
    seen = set()
    while len(seen) < 2 and proc.poll() is None:
        if ckpt.is_file():
            seen.add(ckpt.stat().st_mtime_ns)
        time.sleep(0.005)
    proc.kill()
    proc.wait()
    assert len(seen) == 2, "the run ended before it was killed"
    with netCDF4.Dataset(killed) as ds:
        assert ds.status == "running" and ds.dimensions["time"].size < 3  # does not look complete
    resumed = subprocess.run(args + ["--resume"], capture_output=True, text=True)
    assert resumed.returncode == 0, resumed.stderr
    assert not ckpt.exists()
    a, b = open_result(whole), open_result(killed)
    assert b.attrs["status"] == "complete" and "--resume" in b.attrs["history"]
    for name in a.variables:
        if name != "wall_time":
            assert np.array_equal(a[name].values, b[name].values, equal_nan=True), name  # NaN: no paddle
    again = subprocess.run(args + ["--resume"], capture_output=True, text=True)
    assert again.returncode == 0 and "already complete" in again.stdout


def test_resume_refuses_a_different_scene(tmp_path, scenes):
    out = tmp_path / "r.nc"
    sets = ["numerics.dr=0.02", "numerics.t_end=0.02", "output.times=[0.02]", "output.interval=0.01"]
    assert run_cli(scenes / "solitary_rigid.toml", out, *sets).returncode == 0
    # a run killed before it ends leaves its checkpoint; fake one from a second run's scene
    from isph import checkpoint
    from isph.run import Loop
    from isph.scene import load_scene
    other = load_scene(scenes / "solitary_rigid.toml", sets[:1])
    checkpoint.save(out, Loop(other.to_json(), None, [], 0.0))
    with netCDF4.Dataset(out, "a") as ds:
        ds.status = "running"
    proc = subprocess.run(cli_args(scenes / "solitary_rigid.toml", out, *sets) + ["--resume"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "differs" in proc.stderr and proc.stderr.count("\n") == 1


def test_a_wave_on_the_beach_reads_its_run_up_and_info_reports_it(tmp_path, scenes):
    """The run-up case, coarse and short: the run-up series starts between 0 and the wave's tail
    over the beach (the top row under the shoreline is stretched to the surface there, a few μm
    above the still level), is sampled with the crest's interval, and `isph info` reports it
    against Synolakis's law rather than a crest on a flat bed."""
    from isph.analysis import reference_wave

    out = tmp_path / "runup.nc"
    proc = run_cli(scenes / "runup.toml", out, "numerics.dr=0.04", "numerics.t_end=0.2", "output.times=[0.2]")
    assert proc.returncode == 0, proc.stderr
    ds = open_result(out)
    runup = ds["runup"].values
    sc = ds.attrs["scene"]
    beach = np.linspace(sc.solids[0].bed[0][0], sc.tank.length, 1001)
    tail = float(reference_wave(sc)[0](beach, 0.0).max())
    assert runup.size == ds.sizes["sample"] and -1e-12 <= runup[0] <= tail + 1e-12
    assert np.all(np.isfinite(runup)) and np.all(np.abs(runup) < 0.04)
    info = subprocess.run([sys.executable, "-m", "isph.cli", "info", str(out)], capture_output=True, text=True)
    assert info.returncode == 0 and "run-up R/d" in info.stdout and "Synolakis" in info.stdout
