import re

from snakemake.utils import validate

from isph.scene import load_scene

validate(config, "../schemas/config.schema.yaml")


def _case(spec, overrides):
    """(scene file, --set overrides of the case and its sweep points, --set overrides of the case's
    own run alone): the config's overrides, then the case's own."""
    if isinstance(spec, str):
        return spec, list(overrides), []
    return spec["scene"], list(overrides) + spec.get("overrides", []), spec.get("alone", [])


def _runs(config):
    """Every run: name -> (scene file, --set overrides). Sweep points are named
    <sweep>__<case>__<value>; a sweep's ``proportional`` keys are set to their factor times the
    value (a time step refined with the spacing)."""
    cases = {name: _case(spec, config.get("overrides", [])) for name, spec in config["cases"].items()}
    runs = {name: (scene, shared + alone) for name, (scene, shared, alone) in cases.items()}
    for sweep, spec in config["sweeps"].items():
        if spec.get("proportional") and not all(isinstance(v, (int, float)) for v in spec["values"]):
            raise ValueError(f"sweeps.{sweep}.proportional: the sweep's values must be numbers")
        for case in spec["cases"]:
            if case not in config["cases"]:
                raise ValueError(f"sweeps.{sweep}.cases: {case!r} is not one of the cases")
            scene, case_overrides, _ = cases[case]
            for value in spec["values"]:
                overrides = (case_overrides + spec.get("overrides", []) + [f"{spec['key']}={value}"]
                             + [f"{key}={factor * value}" for key, factor in spec.get("proportional", {}).items()])
                runs[f"{sweep}__{case}__{value}"] = (scene, overrides)
    return runs


RUNS = _runs(config)
SCENES = {name: load_scene(*RUNS[name]) for name in RUNS}  # a bad sweep value stops here, before any run


def _same_as(scenes):
    """Runs whose resolved scene is an earlier run's (e.g. a sweep point at the default value):
    name -> that earlier run, which is the one simulated."""
    first, same = {}, {}
    for name, scene in scenes.items():
        same_scene = first.setdefault(scene.to_json(), name)
        if same_scene != name:
            same[name] = same_scene
    return same


SAME_AS = _same_as(SCENES)
MEASURED = {"porous_dam_break": ("measured_surface", "data/reference/liu1999_free_surface.csv"),  # scene: the kind
            "dam_break": ("measured_front", "data/reference/martin_moyce1952_surge_front.csv")}  # and file of its measurement
SIMULATED = [name for name in RUNS if name not in SAME_AS]
# the cases whose start the Euler equations evolve too (isph.potential_flow: the limit the runs converge to)
FLOWS = [case for case in ("solitary_rigid", "solitary_wall") if case in RUNS]
FLOW_FILES = expand("results/flows/{case}.nc", case=FLOWS)


def cost(name):
    """Rough cost of a run, in particle-steps / 1e6 (tank cells × steps), to start the largest first."""
    sc = SCENES[name]
    n = sc.numerics
    steps = n.t_end / (n.dt or n.dt_max)
    return int(sc.tank.length * sc.tank.height / n.dr ** 2 * steps / 1e6)


def one_of(names):
    """A wildcard constraint matching exactly these names."""
    return "|".join(re.escape(n) for n in names) or "(?!)"


def sweep_runs(*sweeps):
    """The runs of these sweeps, sweep by sweep."""
    return [name for sweep in sweeps for name in RUNS if name.startswith(f"{sweep}__")]


# the sweep tables (results/tables/<table>.csv) and the runs in each
TABLES = {"interface": [c for c in ["solitary_porous"] if c in RUNS] + sweep_runs("interface_width", "interface_model"),
          "dr": sweep_runs("dr"), "tolerance": sweep_runs("tolerance"),
          "courant": sweep_runs("courant", "courant_dam_break"), "dam_break_dr": sweep_runs("dr_dam_break"),
          "convergence": sweep_runs("convergence", "convergence_euler", "convergence_euler_own_depth",
                                    "convergence_no_shifting", "dr", "dr_no_shifting", "surface_depth"),
          "runup": [n for n in SIMULATED if SCENES[n].name == "runup"]}  # both heights, every spacing
TABLE_FILES = expand("results/tables/{table}.csv", table=[*TABLES, "orders"])  # orders: from the convergence table
