"""`isph bench`: the figures it prints add up (it asserts no speed: a benchmark prints figures)."""

from pathlib import Path

from isph.bench import measure
from isph.cli import main
from isph.scene import load_scene

SCENES = Path(__file__).resolve().parent.parent / "data" / "scenes"


def test_pressure_solve_split_adds_up_to_its_stage():
    """Assembly, hierarchy builds and solve are parts of the pressure_solve stage: together no
    more than it, and most of it (the rest is copying the pressure in and out)."""
    row = measure(load_scene(SCENES / "dam_break.toml", ["numerics.dr=0.04"]), steps=5)
    stage = row["stage_seconds_per_step"]["pressure_solve"]
    parts = sum(row["ppe_seconds_per_step"].values())
    assert row["steps"] == 5 and 0.5 * stage < parts <= stage
    assert row["hierarchy_builds"] >= 0 and row["peak_memory_mb"] > 0


def test_bench_on_any_scene_at_its_own_spacing(capsys):
    assert main(["bench", "--scene", str(SCENES / "still_tank.toml"), "--steps", "3", "--set", "numerics.dr=0.02"]) == 0
    out = capsys.readouterr().out
    assert "still_tank dr=0.02" in out and "pressure solve, ms/step: assemble" in out and "peak memory" in out
