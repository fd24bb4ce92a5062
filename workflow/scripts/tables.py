"""Sweep tables from the per-run summaries: the interface layer (B, model), and dr, the solver
tolerance and the time step's C with run time (the dam break's front against the measured one);
the run-up against Synolakis's law;
the convergence sweeps with each run's errors, and from them the observed orders and the
Richardson limits (`isph.convergence`)."""

import csv
import json
from pathlib import Path

from isph.convergence import observed_order, richardson

CONVERGENCE_TIME = "1.2"  # s: the output time of the profile RMS in the convergence table (the paper's last profile)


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
            "tolerance": sc["numerics"]["tolerance"], "courant": sc["numerics"]["courant"],
            "amplitude": sc["initial"]["amplitude"],
            "status": summary["status"], "error_percent": _error(summary),
            "front_rms": summary.get("measured_front", {}).get("rms"),
            "front_rms_column_width": summary.get("measured_front", {}).get("column_width"), "steps": summary["steps"],
            "ppe_iterations": summary["ppe_iterations_mean"],
            "celerity_error_percent": summary.get("rigid", {}).get("celerity_error_percent"),
            "wall_seconds": summary["wall_seconds"], "particles": summary["particles"],
            "particle_steps": summary["particle_steps"]}


def _runup_row(name, summary):
    """A run-up run: its wave and spacing, and its greatest run-up against Synolakis's law."""
    sc, runup = summary["scene"], summary.get("runup", {})
    height, dr = sc["initial"]["amplitude"], sc["numerics"]["dr"]
    depth = sc["initial"]["depth"] or sc["water"]["level"]  # `Scene.wave_depth`
    return {"run": name, "dr": dr, "height_over_depth": height / depth, "height_over_dr": height / dr,
            "cot_beta": runup.get("cot_beta"), "status": summary["status"],
            "runup_over_depth": runup.get("runup_over_depth"), "law_over_depth": runup.get("law_over_depth"),
            "runup_error_percent": runup.get("error_percent"), "runup_over_dr": runup.get("runup_over_dr"),
            "peak_over_depth": runup.get("peak_over_depth"), "peak_error_percent": runup.get("peak_error_percent"),
            "time": runup.get("time"),
            "wall_seconds": summary["wall_seconds"], "particles": summary["particles"], "steps": summary["steps"]}


def _ratio(summary):
    """Mean crest height over its reference ((27) over a porous bed, else the run's wave)."""
    part = summary.get("porous") or summary.get("rigid") or {}
    return part.get("height_ratio_mean")


def _convergence_row(name, summary):
    """A dr-sweep run: its sweep, whether it shifts, the surface particles' depth, its errors and the
    pressure solve's effort."""
    rigid = summary.get("rigid", {})
    return {"run": name, "sweep": name.split("__")[0], "case": summary["scene"]["name"],
            "dr": summary["scene"]["numerics"]["dr"], "shifting": summary["scene"]["numerics"]["shifting"],
            "shifting_coefficient": summary["scene"]["numerics"]["shifting_coefficient"],
            "surface_depth": summary["scene"]["numerics"]["surface_depth"],
            "status": summary["status"], "error_percent": _error(summary),
            "celerity_error_percent": rigid.get("celerity_error_percent"),
            "profile_rms": rigid.get("profile_rms_over_a", {}).get(CONVERGENCE_TIME),
            "height_ratio": _ratio(summary), "initial_height_ratio": rigid.get("initial_height_ratio"),
            "crest_cells": summary["scene"]["initial"]["amplitude"] / summary["scene"]["numerics"]["dr"],
            "ppe_iterations": summary["ppe_iterations_mean"],
            "submerged_surface": max(summary["submerged_surface"]["count"]),
            "water_volume_change_percent": summary["water_volume_change_percent"],
            "dt_max": summary["scene"]["numerics"]["dt_max"],
            "mean_dt": summary["scene"]["numerics"]["t_end"] / summary["steps"] if summary["status"] == "complete" else None,
            "particles": summary["particles"], "steps": summary["steps"], "wall_seconds": summary["wall_seconds"]}


def _whole(cells):
    """Whether the crest a spans a whole number of spacings: then the initial lattice's top cell
    ends at the crest itself; otherwise the crest is cut or raised by up to dr/2 (the convergence page)."""
    return abs(cells - round(cells)) < 1e-6


def _orders(rows):
    """Per sweep and case, over its complete runs: the observed order of the height error with its
    standard error, whether the error falls at every refinement, and the Richardson limit of the
    mean height ratio from the two finest spacings, at the method's order: the exact case's sweep
    with shifting and the surface particles' depth as the sweep has them."""
    def complete(key):
        return sorted((r for r in rows if (r["sweep"], r["case"]) == key and r["status"] == "complete"),
                      key=lambda r: -r["dr"])

    def order_of(key, whole_crest=False):
        done = [r for r in complete(key) if not whole_crest or _whole(r["crest_cells"])]
        return observed_order([r["dr"] for r in done], [r["error_percent"] for r in done])

    method = {(True, "spacing"): order_of(("convergence", "solitary_exact")),
              (False, "spacing"): order_of(("convergence_no_shifting", "solitary_exact")),
              (True, "own"): order_of(("convergence_euler_own_depth", "solitary_exact"))}
    out = []
    for key in dict.fromkeys((r["sweep"], r["case"]) for r in rows):
        done = complete(key)
        errors = [r["error_percent"] for r in done]
        order, order_error = order_of(key)
        p, p_error = method[(done[0]["shifting"], done[0]["surface_depth"])] if done else (float("nan"),) * 2
        limit, limit_error = richardson([r["dr"] for r in done], [r["height_ratio"] for r in done], p, p_error)
        whole, whole_error = order_of(key, whole_crest=True)
        out.append({"sweep": key[0], "case": key[1], "points": len(done),
                    "monotone": all(b < a for a, b in zip(errors, errors[1:])),
                    "order": order, "order_error": order_error,
                    "whole_crest_points": sum(_whole(r["crest_cells"]) for r in done),
                    "order_whole_crest": whole, "order_whole_crest_error": whole_error, "richardson_order": p,
                    "height_ratio_limit": limit, "height_ratio_limit_error": limit_error})
    return out


CREST_RESOLUTION = 0.1  # / dr: the fitted crest height's resolution (tests/test_surface.py)


def _courant_bars(rows):
    """Whether each run of the time-step sweep keeps its case's bar: it completes, and its error
    is no worse than at the paper's C = 0.1 by more than the resolution of what is measured: for a
    wave, the height error by 0.1 dr/a (the crest fit's resolution); for a dam break, the front's
    RMS difference from the measured one (in Z = x/a) by one spacing dr/a (the front is a
    particle's position)."""
    paper = {r["case"]: r for r in rows if r["courant"] == 0.1 and r["status"] == "complete"}
    for r in rows:
        reference = paper.get(r["case"])
        if r["status"] != "complete" or reference is None:
            r["keeps_bar"] = False
        elif r["front_rms"] is not None:
            r["keeps_bar"] = r["front_rms"] <= reference["front_rms"] + r["dr"] / r["front_rms_column_width"]
        else:
            a = r["amplitude"]
            r["keeps_bar"] = r["error_percent"] <= reference["error_percent"] + 100 * CREST_RESOLUTION * r["dr"] / a
    return rows


def write(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


def main(tables, out):
    for table, names in tables.items():
        if not names:
            raise SystemExit(f"tables: no runs for the {table} table; the config needs its sweep")
        if table == "convergence":
            rows = [_convergence_row(n, _load(n)) for n in names]
            write(out[table], rows)
            write(out["orders"], _orders(rows))
        elif table == "runup":
            write(out[table], sorted((_runup_row(n, _load(n)) for n in names),
                                     key=lambda r: (r["height_over_depth"], -r["dr"])))
        elif table == "courant":
            write(out[table], _courant_bars([_row(n, _load(n)) for n in names]))
        else:
            write(out[table], [_row(n, _load(n)) for n in names])


main(snakemake.params.tables, snakemake.output)  # noqa: F821
