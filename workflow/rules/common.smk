from snakemake.utils import validate

validate(config, "../schemas/config.schema.yaml")


def _runs(config):
    """Every run: name -> (scene file, --set overrides). Sweep points are named
    <sweep>__<case>__<value>."""
    runs = {name: (scene, list(config.get("overrides", []))) for name, scene in config["cases"].items()}
    for sweep, spec in config["sweeps"].items():
        for case in spec["cases"]:
            if case not in config["cases"]:
                raise ValueError(f"sweeps.{sweep}.cases: {case!r} is not one of the cases")
            for value in spec["values"]:
                overrides = runs[case][1] + spec.get("overrides", []) + [f"{spec['key']}={value}"]
                runs[f"{sweep}__{case}__{value}"] = (config["cases"][case], overrides)
    return runs


RUNS = _runs(config)


def sweep_runs(sweep):
    return [name for name in RUNS if name.startswith(f"{sweep}__")]
