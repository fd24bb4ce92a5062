"""The data behind each figure and table of the book, checked where the workflow left it
(results/, from config/quick.yaml in CI): each page's variables exist with their units, the
numbers are finite, and what the pages say of them holds."""

import csv
import json
import re
from pathlib import Path

import numpy as np
import pytest

from isph.analysis import (VALIDATION_WINDOW, against_flow, crest_validation, describe, inside_solids, open_result, over_the_walls, profile, read_measured_surface, settled_level,
                           speed_by_depth, submerged_surface, time_averaged_pressure)
from test_paddle import AT_REST as PADDLE_AT_REST, START as PADDLE_START

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "results"
pytestmark = pytest.mark.skipif(not (RESULTS / "tables" / "dr.csv").is_file(),
                                reason="no workflow results: run `snakemake -c2 reproduce-all` first")


def summary(name):
    return json.loads((RESULTS / "summaries" / f"{name}.json").read_text())


def table(name):
    with open(RESULTS / "tables" / f"{name}.csv") as f:
        return list(csv.DictReader(f))


def test_every_run_was_summarised_and_the_cases_completed():
    """Sweep points may fail (that is data: the stability page lists them); the cases may not."""
    runs = sorted(p.stem for p in (RESULTS / "runs").glob("*.nc"))
    assert runs
    for name in runs:
        s = summary(name)
        assert s["status"] in ("complete", "failed") and s["steps"] > 0
        if "__" not in name:
            assert s["status"] == "complete", (name, s["failure"])


def test_rigid_figures_3_to_6():
    ds = open_result(RESULTS / "runs" / "solitary_rigid.nc")
    for name, units in [("x", "m"), ("y", "m"), ("crest_height", "m"), ("crest_x", "m"), ("sample_time", "s")]:
        assert ds[name].attrs["units"] == units
    for t in (0.1, 0.7, 1.2):
        x, eta, t_out = profile(ds, t)
        assert t_out == pytest.approx(t) and np.isfinite(eta).mean() > 0.9
    v = summary("solitary_rigid")["rigid"]
    assert abs(v["celerity_error_percent"]) < 2.0  # the validation page's bar
    assert all(np.isfinite(r) for r in v["profile_rms_over_a"].values())


def test_convergence_page_potential_flow():
    """The Euler equations' crest of the rigid case's start and each run against it."""
    flow = open_result(RESULTS / "flows" / "solitary_rigid.nc")
    t = flow.sample_time.values
    assert t[0] == 0.0 and t[-1] >= VALIDATION_WINDOW[1]
    assert np.ptp(flow.volume.values) < 1e-7 * flow.volume.values[0]  # as tests/test_potential_flow.py
    assert abs(flow.attrs["energy_change"]) < 1e-6
    alone = crest_validation(flow)
    assert alone["initial_height_ratio"] == pytest.approx(1.0, abs=1e-6)  # it starts on (25) itself
    assert all(np.isfinite(alone[k]) for k in ("crest_height_mre_percent", "celerity_error_percent"))
    versus = against_flow(open_result(RESULTS / "runs" / "solitary_rigid.nc"), flow)
    assert all(np.isfinite(v) for v in versus.values())


def test_porous_figures_7_to_10():
    ds = open_result(RESULTS / "runs" / "solitary_porous.nc")
    for t in (0.1, 0.7):  # Fig. 8 averages five snapshots around each time
        X, Y, p, hydro, used = time_averaged_pressure(ds, t)
        assert used.size == 5
        water = Y < ds.attrs["scene"].water.level - 0.05
        assert np.isfinite(p[water]).all()
    assert profile(ds, 0.4)[2] == pytest.approx(0.4)  # Fig. 9's snapshot
    v = summary("solitary_porous")["porous"]
    order = np.argsort(v["x"])
    assert np.all(np.diff(np.array(v["theory"])[order]) <= 0)  # (27) decays with the distance travelled
    assert np.isfinite(v["height"]).all() and np.isfinite(v["height_mre_percent"])
    assert v["ratio"][-1] < 1.0  # the porous bed damps the wave more than the rigid one


def test_interface_sweep_table():
    rows = table("interface")
    widths = {float(r["interface_width"]) for r in rows if r["interface_model"] == "paper"}
    assert len(widths) >= 3
    assert all(np.isfinite(float(r["error_percent"])) for r in rows if r["status"] == "complete")


RESOLVED_CREST = 2.0  # a/dr: a crest fewer spacings high than this is not resolved; the quick
# sweep's 0.04 m (a/dr = 1.5, the porous bed's interface layer B = dr a fifth of the bed) errs
# against (27) by 3.8 %, less than 0.025 m's 5.0 % (README, Known limits)


def test_dr_sweep_converges():
    """Each bed's height error at the finest dr is below the error at the coarsest of the spacings
    that resolve the crest (a/dr ≥ RESOLVED_CREST)."""
    rows = [r for r in table("dr") if r["status"] == "complete"]
    for case in {r["case"] for r in rows}:
        mine = sorted((float(r["dr"]), float(r["error_percent"])) for r in rows
                      if r["case"] == case and float(r["amplitude"]) / float(r["dr"]) >= RESOLVED_CREST)
        assert len(mine) >= 2 and mine[0][1] < mine[-1][1], (case, mine)


def test_book_shows_the_numbers_of_the_data():
    html = (ROOT / "book" / "_build" / "html" / "porous.html").read_text()
    assert f"{summary('solitary_porous')['porous']['height_mre_percent']:.2f}" in html


def test_tolerance_table_and_the_residuals_it_promises():
    """The cost page's tolerance figure: each bed at two or more tolerances, and every solve of a
    finished run reached its tolerance."""
    rows = table("tolerance")
    for case in {r["case"] for r in rows}:
        assert len({r["tolerance"] for r in rows if r["case"] == case}) >= 2
    for r in rows:
        if r["status"] == "complete":
            ds = open_result(RESULTS / "runs" / f"{r['run']}.nc")
            assert ds["ppe_residual"].values.max() <= float(r["tolerance"]) * 1.0001, r["run"]
            assert np.isfinite(float(r["error_percent"]))


def test_runs_of_the_same_scene_hold_the_same_data():
    """A sweep point at a default value is a copy of the run with that scene (rule same_run)."""
    by_scene = {}
    for path in sorted((RESULTS / "runs").glob("*.nc")):
        ds = open_result(path)
        by_scene.setdefault(ds.attrs["scene"].to_json(), []).append(ds)
    groups = [g for g in by_scene.values() if len(g) > 1]
    assert groups, "the config should sweep through at least one default value"
    for first, *others in groups:
        for other in others:
            assert np.array_equal(first["x"].values, other["x"].values)


def test_every_simulated_run_has_its_rule_time():
    """The reproduce page's table of rule times: one benchmark per simulated (not copied) run."""
    scenes = {open_result(p).attrs["scene"].to_json() for p in (RESULTS / "runs").glob("*.nc")}
    timed = [f for f in (RESULTS / "benchmarks").glob("*.tsv") if f.stem != "tables"]
    assert len(timed) >= len(scenes)
    assert (RESULTS / "benchmarks" / "tables.tsv").is_file()
    assert len(list((RESULTS / "benchmarks" / "summary").glob("*.tsv"))) == len(list((RESULTS / "runs").glob("*.nc")))


def test_info_reports_the_porous_error_of_the_summary():
    """`isph info` on the porous case gives the same error against (27) as the porous page."""
    text = describe(RESULTS / "runs" / "solitary_porous.nc")
    assert f"against (27): wave-height error {summary('solitary_porous')['porous']['height_mre_percent']:.2f} %" in text


def test_long_run_at_the_defaults_reaches_its_end():
    """The stability page's long run (issue 5): at the default settings it runs to t_end."""
    names = [p.stem for p in (RESULTS / "summaries").glob("long_run__*.json")]
    assert names
    for name in names:
        s = summary(name)
        assert s["status"] == "complete", (name, s["failure"])


def test_long_runs_keep_their_water_level():
    """The stability page's long-run figure: for each long run a level record at every field
    output it reached and, where it ran past the first second of settling, a drift smaller than a
    quarter of a particle spacing over the record (the resolution of the measured surface,
    tests/test_surface.py); the page prints the same drift."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    names = [p.stem for p in (RESULTS / "summaries").glob("long_run*.json")]
    assert names
    for name in names:
        s = summary(name)
        level, dr = s["water_level"], s["scene"]["numerics"]["dr"]
        t = np.array(level["time"])
        assert np.isfinite(level["mean_eta"]).all()
        assert t[-1] <= open_result(RESULTS / "runs" / f"{name}.nc").attrs["t_reached"] + 1e-9
        if np.count_nonzero(t >= level["settle"]) >= 2:
            drift = level["drift_per_second"] * (t[-1] - level["settle"])
            assert abs(drift) < dr / 4, name
            assert f"({1e3 * drift:+.2f} mm to t = {t[-1]:g} s)" in html


def test_hydrostatic_tank_figure():
    """The stability page's hydrostatic-tank figure: each tank's speed record runs to its end, the
    page prints its last value, and the default one, of which the page says it stays still, ends
    under issue 2's bar of 1 % of √(g d) (its bed pressure is tested in tests/test_runs.py)."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    for label, name in [("corrected gradient (default)", "still_tank"),
                        ("symmetric gradient", "still_tank_gradient__still_tank__symmetric")]:
        ds = open_result(RESULTS / "runs" / f"{name}.nc")
        sc = ds.attrs["scene"]
        assert ds["max_speed"].attrs["units"] == "m s-1"
        t = ds["sample_time"].values
        assert t[-1] == pytest.approx(sc.numerics.t_end)
        speed = ds["max_speed"].values / np.sqrt(sc.water.gravity * sc.water.level)
        assert np.isfinite(speed).all()
        assert f"{label}: max |u| / √(g d) {100 * speed[-1]:.2f} % at t = {t[-1]:.1f} s" in html
        if name == "still_tank":
            assert speed[-1] < 0.01


def test_interior_surface_figure():
    """The stability page's figure of the free surface inside the water: for each bed, with the
    interior test and without, the count of flagged particles deep under the surface is the
    count the NetCDF fields give, the iterations are those of every step, and the page prints
    them."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    for case in ("solitary_rigid", "solitary_porous"):
        for value in ("1.9", "0"):
            name = f"interior_divergence__{case}__{value}"
            s = summary(name)
            ds = open_result(RESULTS / "runs" / f"{name}.nc")
            assert s["scene"]["numerics"]["interior_divergence"] == float(value)
            assert submerged_surface(ds)["count"] == s["submerged_surface"]["count"]
            its = ds["ppe_iterations"].values
            assert its.size == s["steps"] and its.min() >= 1
            assert s["ppe_iterations_mean"] == pytest.approx(its.mean())
            assert (f"at most {max(s['submerged_surface']['count'])} flagged particles more than 3 dr under "
                    f"the surface; {s['ppe_iterations_mean']:.1f} PPE iterations a step") in html


def test_dam_break_against_a_block():
    """Issue 20's bars on the stability page's obstacle section: the case and its dr sweep complete,
    with no fluid particle inside the block at any output time (counted afresh from the file) and
    the water volume within 1 % of its start (Σ m/ρ, surface particles at ρ0: the water compresses
    or expands by less than that); the page prints how every obstacle run ended."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    runs = sorted(p.stem for p in (RESULTS / "runs").glob("*.nc") if "dam_break_obstacle" in p.stem)
    held = [n for n in runs if n == "dam_break_obstacle" or n.startswith("obstacle_dr__")]
    assert "dam_break_obstacle" in held
    for name in held:
        s = summary(name)
        ds = open_result(RESULTS / "runs" / f"{name}.nc")
        assert s["status"] == "complete", (name, s["failure"])
        assert inside_solids(ds)["count"] == s["inside_solids"]["count"]
        assert max(s["inside_solids"]["count"]) == 0, name
        assert s["water_volume_change_percent"] < 1.0, name
    s = summary("dam_break_obstacle")
    assert (f"at most 0 fluid particles inside the block at an output; water volume within "
            f"{s['water_volume_change_percent']:.2f} %") in html
    for name in runs:
        if "__" in name:
            s = summary(name)
            assert (f"{name.split('__')[-1]}: {s['status']}; at most {max(s['inside_solids']['count'])} inside "
                    f"the block") in html


def test_the_push_on_the_block_behind_its_figure():
    """The obstacle section's figure of the water's push on the block: one column of forces, NaN
    at t = 0 (before a pressure solve), finite after; in the still layer, before the surge can reach
    the block (the column's front at most 2√(g H) fast, Ritter's dam break, so not before
    (x0 − x1 of the column)/(2√(g H))), each side's push the other's to within 1 % of it (the
    collapse reaches the faces at once through the incompressible pressure: 1.4e-4 of it at
    dr = 0.01 m), and the dry top nothing; the page prints the largest push along the flow and its
    time."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    ds = open_result(RESULTS / "runs" / "dam_break_obstacle.nc")
    sc = ds.attrs["scene"]
    fx, fy, t = ds["solid_force_x"].values, ds["solid_force_y"].values, ds["sample_time"].values
    assert fx.shape == fy.shape == (t.size, 1) and ds["solid_force_x"].attrs["units"] == "N m-1"
    assert np.isnan(fx[0, 0]) and np.all(np.isfinite(fx[1:])) and np.all(np.isfinite(fy[1:]))
    column = sc.water_blocks[0]
    arrival = (sc.solids[0].x0 - column.x1) / (2 * np.sqrt(sc.water.gravity * column.y1))
    still = (t > 0) & (t < arrival)
    assert still.sum() >= 5
    layer_push = 0.5 * sc.water.density * sc.water.gravity * sc.water.level ** 2  # on each side
    assert np.all(np.abs(fx[still, 0]) < 0.01 * layer_push) and np.all(np.abs(fy[still, 0]) < 0.01 * layer_push)
    peak = int(np.nanargmax(fx[:, 0]))
    assert f"largest push on the block along the flow {fx[peak, 0]:.1f} N/m at t = {t[peak]:.2f} s" in html


def test_the_water_over_the_block_behind_its_figure():
    """The obstacle section's figure of the water gone over the block: the scene's section at the
    block's lee face; the volume beyond it still, within 0.1 % of the column's volume (a tenth of
    the 1 % volume bar, issue 15; measured 0.014 % at dr = 0.01 m), before the surge can reach the
    block (Ritter's front, as the push's test); never more than the water that stood in front of
    it, to the 1 % bar; the page prints the last sample's."""
    from isph.analysis import crossed_volume

    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    ds = open_result(RESULTS / "runs" / "dam_break_obstacle.nc")
    sc = ds.attrs["scene"]
    assert ds["section_x"].values.tolist() == [sc.solids[0].x1]
    over, t, beyond = crossed_volume(ds)[:, 0], ds["sample_time"].values, ds["volume_beyond"].values[:, 0]
    column = sc.water_blocks[0]
    column_volume = (column.x1 - column.x0) * (column.y1 - column.y0)
    arrival = (sc.solids[0].x0 - column.x1) / (2 * np.sqrt(sc.water.gravity * column.y1))
    assert over[0] == 0.0 and np.all(np.abs(over[t < arrival]) <= 1e-3 * column_volume)
    in_front = ds["water_volume"].values[0] - beyond[0]
    assert np.all(over <= 1.01 * in_front)
    assert f"water over the block by t = {t[-1]:g} s: {over[-1]:.4f} m² per metre of width" in html


def test_the_wave_against_the_wall_behind_the_loads_page():
    """The loads page: the wall case's push on the right wall NaN at t = 0; while the crest is
    still more than 3.8/k from the wall (k of (25); t < (L − x0 − 3.8/k)/c), isph's push the still
    water's ρ0 g d²/2 within the bed pressure's 2 % bar (the Euler push, its tail's, is within
    0.74 % of it there); the Euler equations' run-up at the wall within ε⁴ d of Su & Mirie's third
    order (the order they leave out; measured 0.0011 m of 0.0016); and the page prints
    `wall_validation`'s numbers, for the case and for each run of its spacing sweep."""
    from isph.analysis import wall_validation
    from isph.euler_wave import euler_celerity

    html = (ROOT / "book" / "_build" / "html" / "loads.html").read_text()
    ds = open_result(RESULTS / "runs" / "solitary_wall.nc")
    flow = open_result(RESULTS / "flows" / "solitary_wall.nc")
    sc = ds.attrs["scene"]
    a, d, g = sc.initial.amplitude, sc.water.level, sc.water.gravity
    push, t = ds["wall_push"].values[:, 1], ds["sample_time"].values
    still = 0.5 * sc.water.density * g * d**2
    reach = 3.8 / np.sqrt(3 * a / (4 * d**3))
    before = (sc.tank.length - sc.initial.crest_x - reach) / euler_celerity(a, d, g)
    assert np.isnan(push[0]) and np.all(np.isfinite(push[1:]))
    early = (t > 0) & (t < before)
    assert early.sum() >= 10 and np.all(np.abs(push[early] / still - 1) < 0.02)
    v = wall_validation(ds, flow)
    assert abs(v["euler_runup"] - v["su_mirie_runup"]) < (a / d) ** 4 * d
    assert (f"largest push on the wall: isph {v['push_peak']:.1f} N/m at t = {v['push_peak_time']:.2f} s, the Euler "
            f"equations {v['euler_push_peak']:.1f} N/m at t = {v['euler_push_peak_time']:.2f} s") in html
    assert (f"run-up at the wall: isph R/d = {v['runup'] / d:.3f}, the Euler equations {v['euler_runup'] / d:.3f}, "
            f"Su and Mirie {v['su_mirie_runup'] / d:.3f}") in html
    sweep = sorted((RESULTS / "runs").glob("wall_dr__solitary_wall__*.nc"))
    assert sweep  # the table by spacing: each of its runs summarised, a complete one's push RMS printed
    for path in sweep:
        if summary(path.stem)["status"] == "complete":
            assert f"{wall_validation(open_result(path), flow)['push_rms']:.4g}" in html
        else:
            assert summary(path.stem)["failure"]


def test_the_highest_water_behind_the_stability_tables():
    """The "over the walls" column and the volume bound of the stability page: each run's
    water_top sample at a field output is that output's highest fluid particle; a run that spilled
    over a wall or lost its volume failed saying so, after the water had risen over the walls or
    past the bound; and the page prints the bound and the largest change of a run that completed."""
    html = (ROOT / "book" / "_build" / "html" / "stability.html").read_text()
    changes = {}
    for path in sorted((RESULTS / "runs").glob("*.nc")):
        ds, s = open_result(path), summary(path.stem)
        fluid = ds["kind"].values == 0
        for t in ds["time"].values:
            k = np.flatnonzero(np.abs(ds["sample_time"].values - t) < 1e-9)
            if k.size:
                assert ds["water_top"].values[k[0]] == ds["y"].sel(time=t).values[fluid].max(), (path.stem, t)
        failure = s["failure"] or ""
        if "spilled over the tank's" in failure:
            assert s["status"] == "failed" and over_the_walls(ds) > 0, path.stem
        if "max_volume_change" in failure:
            bound = s["scene"]["numerics"]["max_volume_change"]
            assert s["water_volume_change_percent"] > bound, path.stem
        if s["status"] == "complete":
            changes[path.stem] = s["water_volume_change_percent"]
            assert s["water_volume_change_percent"] <= s["scene"]["numerics"]["max_volume_change"], path.stem
    widest = max(changes, key=changes.get)
    assert f"the largest change of a run that completed: {changes[widest]:.2f} % ({widest})" in html


def test_against_an_experiment():
    """The experiment page: the case compares at every measured time it ran to, each simulated
    surface is inside the tank, and at each time it is closer to the measurement than the water
    left where it stood at t = 0 (the reservoir's level behind the dam, the thin layer beyond), so
    that the RMS it prints says what the flow did; the water volume within 1 % of its start
    (issue 16's bar); every friction and spacing run summarised with the times it reached."""
    measured = read_measured_surface(ROOT / "data" / "reference" / "liu1999_free_surface.csv")
    s = summary("porous_dam_break")
    sc = s["scene"]
    reached = [t for t in measured if t <= sc["numerics"]["t_end"] + 1e-9]
    assert sorted(float(t) for t in s["measured_surface"]) == sorted(reached) and reached
    reservoir = sc["water_blocks"][0]
    for t, c in s["measured_surface"].items():
        x, y = np.array(c["x"]), np.array(c["simulated"])
        assert np.all(np.isfinite(y)) and np.all((y > 0) & (y < sc["tank"]["height"]))
        still = np.where(x < reservoir["x1"], reservoir["y1"], sc["water"]["level"])
        assert c["rms"] < np.sqrt(np.mean((still - np.array(c["measured"])) ** 2)), t
    assert s["water_volume_change_percent"] <= 1.0
    for path in (RESULTS / "runs").glob("pores_*__porous_dam_break__*.nc"):
        run = summary(path.stem)
        assert "measured_surface" in run
        if run["status"] == "complete":  # the spacing table's rows: every measured time
            assert sorted(float(t) for t in run["measured_surface"]) == sorted(reached)


def test_the_water_through_the_dam_behind_its_figure():
    """The experiment page's water through the dam: the case's sections at the dam's two faces;
    what has gone into the dam less what has come through it, the water the pores gained, never
    below the still water they held at t = 0 less the 1 % volume bar's share of the tank's water
    (issue 16); the page prints the model's and the measurement's water through the dam at the
    last measured time, recomputed here from the run and the CSV (`analysis.water_beyond`)."""
    from isph.analysis import crossed_volume, water_beyond

    html = (ROOT / "book" / "_build" / "html" / "experiment.html").read_text()
    measured = read_measured_surface(ROOT / "data" / "reference" / "liu1999_free_surface.csv")
    ds = open_result(RESULTS / "runs" / "porous_dam_break.nc")
    sc, dam = ds.attrs["scene"], ds.attrs["scene"].porous[0]
    assert ds["section_x"].values.tolist() == [dam.x0, dam.x1]
    crossed, t = crossed_volume(ds), ds["sample_time"].values
    still = [water_beyond(sc, [0.0, sc.tank.length], [sc.water.level] * 2, x) for x in sc.output.sections]
    pores_at_start, water = still[0] - still[1], ds["water_volume"].values[0]
    assert np.all(crossed[:, 0] - crossed[:, 1] >= -pores_at_start - 0.01 * water)
    last = max(tm for tm in measured if tm <= t[-1] + 1e-9)
    model = crossed[np.argmin(np.abs(t - last)), 1]
    lab = water_beyond(sc, *measured[last], dam.x1) - still[1]
    assert (f"water through the dam by t = {last:.2f} s: {model:.4f} m² per metre of width in the model, "
            f"{lab:.4f} in the measurement") in html


def test_water_into_a_dry_porous_box():
    """The experiment page's filling figure: the gauges over the box end within half a row of the
    pores' particles of V/(n L), the level the pores holding the water give."""
    ds = open_result(RESULTS / "runs" / "porous_filling.nc")
    sc = ds.attrs["scene"]
    box, water = sc.porous[0], sc.water_blocks[0]
    level = settled_level(ds)
    assert abs(level - (water.y1 - water.y0) / box.porosity) <= sc.numerics.dr / (2 * np.sqrt(box.porosity))


CONVERGENCE_SWEEPS = [("convergence", "solitary_exact"), ("convergence_no_shifting", "solitary_exact"),
                      ("convergence_euler", "solitary_exact"), ("convergence_euler_own_depth", "solitary_exact"),
                      ("dr", "solitary_rigid"), ("dr_no_shifting", "solitary_rigid"), ("surface_depth", "solitary_rigid"),
                      ("dr", "solitary_porous"), ("dr_no_shifting", "solitary_porous")]


def test_convergence_page_tables():
    """The convergence page's figure and tables: each of its nine sweeps has two or more finished
    spacings with finite errors, and an observed order and a Richardson limit; the shifted runs
    keep the water's volume Σ m/ρ within the issue's 1 %."""
    rows = table("convergence")
    orders = {(r["sweep"], r["case"]): r for r in table("orders")}
    for key in CONVERGENCE_SWEEPS:
        mine = [r for r in rows if (r["sweep"], r["case"]) == key and r["status"] == "complete"]
        assert len(mine) >= 2, key
        assert all(np.isfinite(float(r["error_percent"])) for r in mine)
        if key[1] != "solitary_porous":
            assert all(np.isfinite(float(r["profile_rms"])) for r in mine)
        assert np.isfinite(float(orders[key]["order"])) and np.isfinite(float(orders[key]["height_ratio_limit"]))
    for r in rows:
        if r["shifting"] == "True" and r["status"] == "complete":
            assert float(r["water_volume_change_percent"]) < 1.0, r["run"]


def test_each_richardson_limit_is_at_its_methods_order():
    """A sweep's Richardson limit is taken at the order of the exact case's sweep run with the same
    shifting and surface depth: the own-depth sweeps at the own-depth Euler start's, the rest at
    the third-order start's with or without shifting."""
    rows = table("convergence")
    orders = {(r["sweep"], r["case"]): r for r in table("orders")}
    method = {("True", "spacing"): "convergence", ("False", "spacing"): "convergence_no_shifting",
              ("True", "own"): "convergence_euler_own_depth"}
    for (sweep, case), row in orders.items():
        run = next(r for r in rows if (r["sweep"], r["case"]) == (sweep, case))
        exact = orders[method[run["shifting"], run["surface_depth"]], "solitary_exact"]
        assert float(row["richardson_order"]) == float(exact["order"]), (sweep, case)


def test_the_exact_cases_step_is_refined_with_the_spacing():
    """The exact case's sweeps refine the step's cap with dr (a convergence study refines time with
    space, the convergence page): one ratio Δt_max/dr over each sweep, and no run's mean step above
    its cap."""
    rows = [r for r in table("convergence") if r["case"] == "solitary_exact"]
    for sweep in {r["sweep"] for r in rows}:
        ratios = [float(r["dt_max"]) / float(r["dr"]) for r in rows if r["sweep"] == sweep]
        assert len(ratios) >= 2 and max(ratios) == pytest.approx(min(ratios), rel=1e-9), sweep
    for r in rows:
        if r["status"] == "complete":
            assert float(r["mean_dt"]) <= float(r["dt_max"]) * (1 + 1e-9), r["run"]


def test_convergence_page_shows_the_exact_cases_numbers():
    """The finest spacing's error of the third-order and the Euler starts (the latter with the
    surface particles at dr/2 and at their own depth), and the ratio of the step's cap to dr."""
    html = (ROOT / "book" / "_build" / "html" / "convergence.html").read_text()
    exact = [r for r in table("convergence") if r["case"] == "solitary_exact"]
    assert f"{float(exact[0]['dt_max']) / float(exact[0]['dr']):.3g} s/m" in html
    for sweep in ("convergence", "convergence_euler", "convergence_euler_own_depth"):
        finest = min((r for r in table("convergence") if r["sweep"] == sweep and r["status"] == "complete"),
                     key=lambda r: float(r["dr"]))
        assert f"{float(finest['error_percent']):.2f}" in html, sweep


def test_shifting_keeps_the_hydrostatic_tank():
    """The hydrostatic tank with shifting: bed pressure within 2 % of ρ g d and speeds under the
    issue's 5 mm/s after 1 s, as without."""
    from isph.analysis import bed_pressure

    ds = open_result(RESULTS / "runs" / "still_tank_shifting__still_tank__true.nc")
    sc = ds.attrs["scene"]
    assert ds.attrs["status"] == "complete" and sc.numerics.shifting
    assert bed_pressure(ds, 1.0) == pytest.approx(sc.water.density * sc.water.gravity * sc.water.level, rel=0.02)
    last = ds.isel(time=-1)
    fluid = ds["kind"].values == 0
    assert np.hypot(last["u"].values[fluid], last["v"].values[fluid]).max() <= 0.005


def test_cost_page_time_step():
    """The cost page's time-step table: each run's bar recomputed from its summary (complete, and
    no worse than at C = 0.1 by the resolution: a dam break's front by one spacing dr/a, a wave's
    height error by a tenth of one, 0.1 dr/a), both cases run at C = 0.1, and the dam-break
    scene's C one that keeps its bar."""
    rows = table("courant")
    assert {r["case"] for r in rows} == {"solitary_rigid", "dam_break"}
    paper = {r["case"]: summary(r["run"]) for r in rows if float(r["courant"]) == 0.1}
    assert set(paper) == {"solitary_rigid", "dam_break"}
    for r in rows:
        s = summary(r["run"])
        numerics = s["scene"]["numerics"]
        assert float(r["courant"]) == numerics["courant"]
        if r["case"] == "dam_break":
            front = s["measured_front"]
            bar = paper["dam_break"]["measured_front"]["rms"] + numerics["dr"] / front["column_width"]
            keeps = s["status"] == "complete" and front["rms"] <= bar
        else:
            bar = (paper["solitary_rigid"]["rigid"]["crest_height_mre_percent"]
                   + 10 * numerics["dr"] / s["scene"]["initial"]["amplitude"])
            keeps = s["status"] == "complete" and s["rigid"]["crest_height_mre_percent"] <= bar
        assert (r["keeps_bar"] == "True") == keeps, r["run"]
    kept = [float(r["courant"]) for r in rows if r["case"] == "dam_break" and r["keeps_bar"] == "True"]
    assert kept and summary("dam_break")["scene"]["numerics"]["courant"] <= max(kept)


def test_dam_break_front():
    """The dam break's front against Martin & Moyce (1952): compared at the measured times it
    reached with the measured front still in the tank, each simulated Z = x/a between the column's
    width (Z = 1) and the far wall, and advancing."""
    for row in table("dam_break_dr"):
        s = summary(row["run"])
        if s["status"] != "complete":
            continue
        front, sc = s["measured_front"], s["scene"]
        a = front["column_width"]
        assert front["T"] and all(z * a < sc["tank"]["length"] for z in front["measured"])
        z = np.array(front["simulated"])
        assert np.all(z >= 1.0) and np.all(z * a <= sc["tank"]["length"]) and np.all(np.diff(z) > 0)
        assert np.isclose(front["rms"], np.sqrt(np.mean((z - front["measured"]) ** 2)))


PADDLE_RUNS = ["paddle_solitary", "paddle_dt__paddle_solitary__0.0005", "paddle_no_shifting__paddle_solitary__0.001",
               "paddle_no_shifting__paddle_solitary__0.0005", "paddle_motion__paddle_solitary__goring"]  # the page's variants
PADDLE_SPACINGS = sorted(p.stem for p in (RESULTS / "runs").glob("paddle_dr__*.nc"))  # and its spacings
PADDLE_COEFFICIENTS = sorted(p.stem for p in (RESULTS / "runs").glob("paddle_shifting__*.nc"))  # and its A


def test_the_paddle_spacings_are_there():
    """The paddle page's spacing section: the case and at least one other spacing, one of them the
    bars' dr = 0.01 m."""
    spacings = {open_result(RESULTS / "runs" / f"{n}.nc").attrs["scene"].numerics.dr
                for n in ["paddle_solitary", *PADDLE_SPACINGS]}
    assert len(spacings) >= 2 and 0.01 in spacings


def test_the_paddle_coefficients_are_there():
    """The paddle page's shifting-coefficient section: the case's A with others below and above it,
    all at the case's spacing."""
    scenes = [open_result(RESULTS / "runs" / f"{n}.nc").attrs["scene"] for n in ["paddle_solitary", *PADDLE_COEFFICIENTS]]
    case = scenes[0].numerics.shifting_coefficient
    coefficients = [s.numerics.shifting_coefficient for s in scenes[1:]]
    assert min(coefficients) < case < max(coefficients) and len(set(coefficients)) == len(coefficients)
    assert {s.numerics.dr for s in scenes} == {scenes[0].numerics.dr}


@pytest.mark.parametrize("name", PADDLE_RUNS + PADDLE_SPACINGS + PADDLE_COEFFICIENTS)
def test_paddle_page(name):
    """The paddle page, each of its runs: the paddle moves forward only and ends at its wave's
    stroke (`paddle_stroke`, to 0.2 %); the crest passes the gauges in order; the celerity is the
    least-squares slope of the fitted crest's position against time between the first and last
    gauge, and the errors are recomputed from the heights and the celerity."""
    from isph.analysis import WALL_CLEARANCE, travelling_crest
    from isph.paddle import paddle_stroke

    if summary(name)["status"] != "complete":  # a sweep point may fail: the page lists it so
        assert "__" in name and summary(name)["failure"]
        return
    ds = open_result(RESULTS / "runs" / f"{name}.nc")
    sc = ds.attrs["scene"]
    x = ds["paddle_x"].values
    assert np.all(np.diff(x) >= 0) and x[-1] == pytest.approx(paddle_stroke(sc), rel=2e-3)
    push, t = ds["wall_push"].values[:, 0], ds["sample_time"].values  # the left wall, the paddle
    assert np.isnan(push[0]) and np.all(np.isfinite(push[1:]))
    rest = (t >= PADDLE_START) & (x < PADDLE_AT_REST * paddle_stroke(sc))  # the page's push while the paddle has
    # barely moved: the still water's, within the bed-pressure bar (tests/test_paddle.py)
    assert rest.sum() >= 3
    assert np.all(np.abs(push[rest] / (0.5 * sc.water.density * sc.water.gravity * sc.water.level ** 2) - 1.0) < 0.02)
    k = int(np.nanargmax(push))  # the push is never negative, so `isph info`'s largest is the page's peak
    assert f"left wall (the paddle): largest push {push[k]:.1f} N/m at t = {t[k]:.2f} s" in describe(RESULTS / "runs" / f"{name}.nc")
    v = summary(name)["paddle"]
    _, crest, crest_x = travelling_crest(ds, sc.paddle.height)  # the page's crest against position, to within
    # a sample of the last gauge: one sample's travel, plus the spacing by which the fitted crest of a
    # particle surface can jump between samples (`isph.surface.crest`)
    reach = (min(max(sc.output.gauges), sc.tank.length - WALL_CLEARANCE) - v["celerity"] * sc.output.interval
             - sc.numerics.dr)
    assert crest.size and np.all(np.isfinite(crest)) and crest_x.max() >= reach
    assert np.all(np.diff(v["arrival"]) > 0) and v["gauge_x"] == sc.output.gauges
    t, crest_x = ds["sample_time"].values, ds["crest_x"].values
    run = (t >= v["arrival"][0] - 1e-9) & (t <= v["arrival"][-1] + 1e-9)  # the crest's samples between the gauges
    assert np.all((crest_x[run] >= min(sc.output.gauges)) & (crest_x[run] <= max(sc.output.gauges)))
    assert v["celerity"] == pytest.approx(np.polyfit(t[run], crest_x[run], 1)[0], rel=1e-6)
    assert v["celerity_error_percent"] == pytest.approx(100 * (v["celerity"] / v["celerity_expected"] - 1))
    ratio = np.array(v["height"]) / sc.paddle.height
    assert np.allclose(ratio, v["height_ratio"]) and v["height_error_percent_max"] == pytest.approx(
        100 * np.max(np.abs(ratio - 1)))


FAR_RUNS = sorted(p.stem for p in (RESULTS / "runs").glob("propagation*.nc"))  # the paddle and convergence pages


def test_the_far_runs_are_there():
    """The paddle page's far wave without shifting, and the convergence page's with it, at two
    spacings or more."""
    assert "propagation__solitary_exact__7.0" in FAR_RUNS
    assert sum(n.startswith("propagation_shifting__") for n in FAR_RUNS) >= 2


@pytest.mark.parametrize("name", FAR_RUNS)
def test_far_wave(name):
    """A wave carried past the validation window (the paddle and convergence pages): its crest is
    tracked from its start to WALL_CLEARANCE short of the end wall, moving forward; the water's
    volume stays within 1 % of its start (the volume bar of the convergence issue); the page's
    celerity, the slope of the tracked crest from the window's start, agrees with the distance
    run over the time taken."""
    from isph.analysis import VALIDATION_WINDOW, WALL_CLEARANCE, far_travel, travelling_crest

    if summary(name)["status"] != "complete":
        assert summary(name)["failure"]
        return
    ds = open_result(RESULTS / "runs" / f"{name}.nc")
    sc = ds.attrs["scene"]
    t, h, x = travelling_crest(ds, sc.initial.amplitude)
    assert t[0] == 0.0 and x[0] == pytest.approx(sc.initial.crest_x, abs=sc.numerics.dr)
    assert x[-1] > sc.tank.length - WALL_CLEARANCE - 0.5 and np.all(np.isfinite(h))
    assert np.all(np.diff(x) > -sc.numerics.dr)  # the fitted crest may step back by less than a spacing
    volume = ds["water_volume"].values
    assert np.max(np.abs(volume / volume[0] - 1)) < 0.01
    f = far_travel(ds)
    moving = np.flatnonzero(t >= VALIDATION_WINDOW[0] - 1e-9)
    mean_speed = (x[-1] - x[moving[0]]) / (t[-1] - t[moving[0]])  # the distance run over the time taken
    # c = √(g(d + H)) changes by H-change / 2(d + H), under 2 % for the height losses of these runs
    # (the convergence page's table), so the fitted slope and the mean speed agree to 2 %
    assert f["celerity"] == pytest.approx(mean_speed, rel=0.02)
    assert f["last_x"] == x[-1] and f["window_x"] <= f["last_x"]
    assert 0 < f["last_ratio"] <= f["window_ratio"] * 1.03  # the wave does not grow past the window by 3 %


def test_runup_page():
    """The run-up page: a row per run-up run (both heights), the cases complete, a run's greatest run-up
    the greatest finite sample of the run's series, Synolakis's law recomputed from the scene's
    H/d and its beach's slope, and the error from the two; the still beach's speeds finite and its
    still run-up within a spacing of 0 (the top of the still water's cells). R is the greatest of
    the series' running median over RUNUP_WINDOW, never above its greatest sample."""
    from isph.analysis import RUNUP_WINDOW, running_median
    from isph.runup import sloping_faces
    from isph.theory import synolakis_runup

    rows = table("runup")
    complete = [r for r in rows if r["status"] == "complete"]
    assert {float(r["height_over_depth"]) for r in complete} == {0.02, 0.04}
    for r in rows:  # the cases complete; a sweep point may fail, and then has no run-up
        assert r["status"] == "complete" or ("__" in r["run"] and not r["runup_over_depth"]
                                             and summary(r["run"])["failure"])
    for r in complete:
        ds = open_result(RESULTS / "runs" / f"{r['run']}.nc")
        sc = ds.attrs["scene"]
        assert ds["runup"].attrs["units"] == "m" and float(r["dr"]) == sc.numerics.dr
        a, b = sloping_faces(sc)
        run, rise = np.abs(b[0] - a[0])
        assert float(r["cot_beta"]) == pytest.approx(19.85, rel=1e-3) and run / rise == pytest.approx(float(r["cot_beta"]))
        d, H = sc.wave_depth, sc.initial.amplitude
        t, runup = ds["sample_time"].values, ds["runup"].values
        assert float(r["runup_over_depth"]) == pytest.approx(np.nanmax(running_median(t, runup, RUNUP_WINDOW)) / d)
        assert float(r["peak_over_depth"]) == pytest.approx(np.nanmax(runup) / d)
        assert float(r["peak_over_depth"]) >= float(r["runup_over_depth"])
        assert float(r["law_over_depth"]) == pytest.approx(synolakis_runup(H, d, run / rise) / d)
        assert float(r["runup_error_percent"]) == pytest.approx(
            100 * (float(r["runup_over_depth"]) / float(r["law_over_depth"]) - 1))
    beach = open_result(RESULTS / "runs" / "still_beach.nc")
    assert beach.attrs["status"] == "complete" and np.all(np.isfinite(beach["max_speed"].values))
    end = float(beach["time"].values[-1])  # the page's table of speed by depth: every particle in one band,
    bands = speed_by_depth(beach, end, [-np.inf, 0.02, 0.04, 0.08, np.inf])  # the fastest the sampled one
    assert sum(b["particles"] for b in bands) == int(np.count_nonzero(beach["kind"].values == 0))
    assert max(b["max_speed"] for b in bands if b["particles"]) == pytest.approx(  # fields are float32
        float(beach["max_speed"].values[np.argmin(np.abs(beach["sample_time"].values - end))]), rel=1e-6)
    assert beach["runup"].values[0] == pytest.approx(0.0, abs=1e-12)
    assert np.nanmax(np.abs(beach["runup"].values)) < beach.attrs["scene"].numerics.dr


def _table_rows(html):
    """The cells of each body row of the page's tables, as text."""
    return [[re.sub(r"<[^>]+>", "", cell).strip() for cell in re.findall(r"<td>(.*?)</td>", row, re.S)]
            for row in re.findall(r"<tr>(.*?)</tr>", html, re.S)]


def test_bars_page_holds_the_results_to_the_issues_bars():
    """The bars page: each row a yes or no; the paper's two cases, the paddle's wave and the still
    beach read from their summaries and runs, each against the bar its issue sets (15: 1.0 % and
    1.5 %; 18: 3 % and 5 mm/s); its count of the bars met is its table's."""
    html = (ROOT / "book" / "_build" / "html" / "bars.html").read_text()
    rows = {cells[1]: cells for cells in _table_rows(html) if len(cells) == 6}
    assert rows and all(cells[4] in ("yes", "no") for cells in rows.values())

    def row(*words):
        (cells,) = [c for check, c in rows.items() if all(w in check for w in words)]
        return cells[3], cells[4]

    rigid = summary("solitary_rigid")["rigid"]["crest_height_mre_percent"]
    assert row("rigid case against (25)") == (f"{rigid:.3f}", "yes" if rigid <= 1.0 else "no")
    porous = summary("solitary_porous")["porous"]["height_mre_percent"]
    assert row("porous case against (27)") == (f"{porous:.3f}", "yes" if porous <= 1.5 else "no")
    paddle = summary("paddle_solitary")["paddle"]["height_error_percent_max"]
    assert row("paddle's wave", "largest height") == (f"{paddle:.2f}", "yes" if paddle <= 3.0 else "no")
    beach = open_result(RESULTS / "runs" / "still_beach.nc")
    speed = float(beach["max_speed"].values[beach["sample_time"].values >= 1.0 - 1e-9].max())
    assert row("still beach") == (f"{1e3 * speed:.1f}", "yes" if speed <= 5e-3 else "no")
    met = sum(cells[4] == "yes" for cells in rows.values())
    assert f"{met} of {len(rows)} bars met." in html
