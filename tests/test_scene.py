"""Every bad input gives a one-line error naming the key and the allowed range, exit 2, no file."""

import pytest

from isph.scene import SceneError, load_scene
from test_runs import run_cli

BAD = [  # (override, words the message must contain)
    ("numerics.dr=0", "numerics.dr"),
    ("numerics.dr=-0.01", "numerics.dr"),
    ("numerics.dr=0.015", "tank.length"),  # 266.7 spacings
    ("water.level=0.203", "water.level"),  # 20.3 spacings: the water would be 0.2 m deep
    ("numerics.dr='fine'", "numerics.dr"),
    ("numerics.t_end=0", "numerics.t_end"),
    ("numerics.kernel='gaussian'", "numerics.kernel"),
    ("numerics.h_over_dr=3", "numerics.h_over_dr"),
    ("numerics.beta=1.5", "numerics.beta"),
    ("numerics.interior_divergence=3", "numerics.interior_divergence"),
    ("numerics.solver='gmres'", "numerics.solver"),
    ("numerics.pressure_gradient='conservative'", "numerics.pressure_gradient"),
    ("numerics.surface_depth='deep'", "numerics.surface_depth"),
    ("numerics.dt=0.05", "numerics.dt"),
    ("numerics.bogus=1", "numerics.bogus"),
    ("water.level=0.5", "water.level"),
    ("water.gravity=true", "water.gravity"),
    ("initial.amplitude=0.2", "initial.amplitude / depth"),
    ("initial.crest_x=5.0", "initial.crest_x"),
    ("output.times=[0.5, 2.0]", "output.times"),
    ("output.gauges=[7.0]", "output.gauges"),
    ("output.sections=[0.0]", "output.sections"),  # on the left wall: nothing crosses it
    ("output.sections=[1.0, 4.5]", "output.sections"),
    ("output.sections=0.5", "output.sections"),  # not a list
    ("output.probes=[[1.0, 0.5]]", "output.probes"),  # above the tank's walls
    ("output.probes=[[-0.1, 0.1]]", "output.probes"),  # outside the tank
    ("output.probes=[1.0, 0.1]", "output.probes"),  # not a list of points
    ("output.probes=[[1.0, 0.1, 0.2]]", "output.probes"),
    ("tank.colour='red'", "tank.colour"),
    ("nosection.key=1", "--set"),
    ("initial.theory='tanaka'", "initial.theory"),
    ("numerics.shifting_coefficient=0", "numerics.shifting_coefficient"),
    ("numerics.shifting_coefficient=25", "numerics.shifting_coefficient"),
    ("numerics.shifting='yes'", "numerics.shifting"),
]

BAD_EXACT = [  # the third-order wave's own limits
    ("initial.amplitude=0.1", "initial.amplitude / depth"),  # a/d = 0.5 > GRIMSHAW_LIMIT
    ("initial.velocity='boussinesq'", "initial.velocity"),
]


BAD_POROUS = [  # the same, on the porous scene
    ("porous.porosity=0", "porous[0].porosity"),
    ("porous.porosity=1.0", "porous[0].porosity"),
    ("porous.porosity=1.2", "porous[0].porosity"),
    ("porous.y1=0.45", "porous[0].y1"),  # a porous layer above the water
    ("porous.y1=0.205", "porous[0].y1"),  # between two cell faces
    ("porous.grain_diameter=-0.001", "porous[0].grain_diameter"),
    ("interface.width=-0.01", "interface.width"),
    ("interface.model='gui'", "interface.model"),
    ("numerics.drag='implicit-ish'", "numerics.drag"),
    ("porous.alpha=200", "porous[0].alpha"),  # a key the paper's law does not read
    ("porous.bed_decay=4", "porous[0].bed_decay"),  # a profile in the paper's block volume
]


BAD_PORES = [  # the same, on the emergent porous dam (Engelund's law, pores holding the water)
    ("porous.x1=1.0", "porous[0]"),  # outside the tank
    ("porous.porosity=1.0", "porous[0].porosity"),
    ("porous.law='ergun'", "porous[0].law"),
    ("porous.permeability=1e-8", "porous[0].permeability"),  # a key Engelund's law does not read
    ("porous.alpha=0", "porous[0].alpha"),
    ("porous.beta=-1.1", "porous[0].beta"),
    ("porous.grain_diameter=0", "porous[0].grain_diameter"),
    ("porous.volume='bulk'", "porous[0].volume"),
    ("porous.volume='block'", "porous[0].y1"),  # the paper's block must start under water
    ("porous.bed_decay=-1", "porous[0].bed_decay"),
    ("porous.bed_decay=25", "porous[0].bed_decay"),
    ("porous.y0=0.01", "porous[0].bed_decay"),  # the profile's base must rest on the bed
    ("numerics.pressure_gradient='symmetric'", "porous[0].volume"),
    ("numerics.shifting=true", "porous[0].volume"),
]


@pytest.mark.parametrize("scene, override, words", [("solitary_rigid.toml", *b) for b in BAD]
                         + [("solitary_porous.toml", *b) for b in BAD_POROUS]
                         + [("porous_dam_break.toml", *b) for b in BAD_PORES]
                         + [("solitary_exact.toml", *b) for b in BAD_EXACT])
def test_bad_value_is_rejected_with_the_key_named(scenes, scene, override, words):
    with pytest.raises(SceneError) as err:
        load_scene(scenes / scene, [override])
    message = str(err.value)
    assert words in message and "\n" not in message


def test_own_surface_depth_needs_the_corrected_gradient(scenes):
    with pytest.raises(SceneError, match="numerics.surface_depth = 'own'"):
        load_scene(scenes / "solitary_rigid.toml", ["numerics.surface_depth='own'", "numerics.pressure_gradient='symmetric'"])
    assert load_scene(scenes / "solitary_rigid.toml", ["numerics.surface_depth='own'"])


def test_the_euler_wave_has_its_own_velocity_and_the_solitary_limit(scenes):
    """initial.theory = 'euler' takes no initial.velocity, and waves up to the solitary limit
    (a/d = 0.5 is refused for the third-order wave, not for the Euler one)."""
    with pytest.raises(SceneError, match="initial.velocity"):
        load_scene(scenes / "solitary_exact.toml", ["initial.theory='euler'", "initial.velocity='boussinesq'"])
    assert load_scene(scenes / "solitary_exact.toml", ["initial.theory='euler'", "initial.amplitude=0.1"])


def test_missing_file_and_unknown_section(tmp_path, scenes):
    with pytest.raises(SceneError, match="no such scene file"):
        load_scene(tmp_path / "nope.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text((scenes / "still_tank.toml").read_text() + "\n[porosity]\nn = 0.3\n")
    with pytest.raises(SceneError, match="porosity: unknown section"):
        load_scene(bad)


def test_overrides_and_defaults_resolve(scenes):
    s = load_scene(scenes / "solitary_rigid.toml", ["numerics.dr=0.02"])
    assert s.numerics.dr == 0.02 and s.numerics.kernel == "cubic" and s.wave_depth == 0.2


@pytest.mark.parametrize("scene, override", [("solitary_rigid", o) for o in (
    "numerics.dr=0", "initial.amplitude=0.2", "numerics.bogus=1", "numerics.dt=0.05", "numerics.t_end=-1")]
    + [("porous_dam_break", o) for o in ("porous.alpha=0", "porous.x1=1.0", "porous.permeability=1e-8")]
    + [("runup", o) for o in ("solids.bed=[[6.0, 0.0], [5.0, 0.3]]", "solids.bed=[[6.0, 0.0], [13.0, 0.3]]",
                              "solids.polygon=[[6.0, 0.0], [7.0, 0.0], [7.0, 0.1]]")])
def test_cli_exits_2_and_writes_nothing(tmp_path, scenes, scene, override):
    out = tmp_path / "x.nc"
    proc = run_cli(scenes / f"{scene}.toml", out, override)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and proc.stderr.count("\n") == 1
    assert not out.exists()


@pytest.mark.parametrize("override", ["initial.theory='tanaka'", "initial.amplitude=0.1",
                                      "numerics.shifting_coefficient=-1"])
def test_cli_exits_2_and_writes_nothing_for_the_exact_wave_and_shifting(tmp_path, scenes, override):
    out = tmp_path / "x.nc"
    proc = run_cli(scenes / "solitary_exact.toml", out, override)
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and proc.stderr.count("\n") == 1
    assert not out.exists()


def test_cli_missing_scene_file_exits_2_and_writes_nothing(tmp_path):
    out = tmp_path / "x.nc"
    proc = run_cli(tmp_path / "nope.toml", out)
    assert proc.returncode == 2 and "no such scene file" in proc.stderr and proc.stderr.count("\n") == 1
    assert not out.exists()


def test_a_result_files_scene_reads_back_as_the_same_scene(scenes):
    """`Scene.from_json` of what a result file stores gives the resolved scene it was run with."""
    from isph.scene import Scene

    for path in sorted(scenes.glob("*.toml")):
        scene = load_scene(path, ["numerics.tolerance=1e-5"])
        again = Scene.from_json(scene.to_json())
        assert again == scene and again.numerics.tolerance == 1e-5 and again.name == path.stem
