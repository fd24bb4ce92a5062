"""Sweep tables from the per-run summaries: the interface layer (B, model) and dr with run time."""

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
            "interface_width": (sc["interface"]["width"] or sc["numerics"]["dr"]) if sc["porous"] else "",
            "status": summary["status"], "error_percent": _error(summary),
            "celerity_error_percent": summary.get("rigid", {}).get("celerity_error_percent"),
            "wall_seconds": summary["wall_seconds"], "particles": summary["particles"],
            "particle_steps": summary["particle_steps"]}


def write(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def main(runs, sweeps, out_interface, out_dr):
    def members(sweep):
        return [n for n in runs if n.startswith(f"{sweep}__")] if sweep in sweeps else []

    interface = ["solitary_porous"] if "solitary_porous" in runs else []
    interface += members("interface_width") + members("interface_model")
    write(out_interface, [_row(n, _load(n)) for n in interface] or [_row(n, _load(n)) for n in runs][:1])
    write(out_dr, [_row(n, _load(n)) for n in members("dr")] or [_row(n, _load(n)) for n in runs][:1])


main(snakemake.params.runs, snakemake.params.sweeps, snakemake.output.interface,  # noqa: F821
     snakemake.output.dr)  # noqa: F821
