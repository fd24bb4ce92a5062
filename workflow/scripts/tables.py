"""Sweep tables from the per-run summaries: the interface layer (B, model), and dr and the solver
tolerance with run time."""

import csv
import json
from pathlib import Path


def _load(name):
    return json.loads(Path(f"results/summaries/{name}.json").read_text())


def _error(summary):
    """The run's headline error (%): height against (27) over a porous bed, else crest height."""
    if "porous" in summary:
        return summary["porous"]["height_mre_percent"]
    if "rigid" in summary:
        return summary["rigid"]["crest_height_mre_percent"]
    return None


def _row(name, summary):
    sc = summary["scene"]
    return {"run": name, "case": sc["name"], "dr": sc["numerics"]["dr"],
            "interface_model": sc["interface"]["model"] if sc["porous"] else "",
            "interface_width": sc["interface"]["width"] if sc["porous"] else "",
            "tolerance": sc["numerics"]["tolerance"],
            "status": summary["status"], "error_percent": _error(summary),
            "celerity_error_percent": summary.get("rigid", {}).get("celerity_error_percent"),
            "wall_seconds": summary["wall_seconds"], "particles": summary["particles"],
            "particle_steps": summary["particle_steps"]}


def write(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def main(tables, out):
    for table, names in tables.items():
        if not names:
            raise SystemExit(f"tables: no runs for the {table} table; the config needs its sweep")
        write(out[table], [_row(n, _load(n)) for n in names])


main(snakemake.params.tables, snakemake.output)  # noqa: F821
