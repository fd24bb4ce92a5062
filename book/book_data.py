"""What every page needs: where the results are, and checks that refuse NaN or missing data."""

import json
import math
import os
from pathlib import Path

from myst_nb import glue

RESULTS = Path(os.environ.get("ISPH_RESULTS", Path(__file__).resolve().parent.parent / "results"))


BARS = {  # the issues' bars (`issues show N`), which the pages and the bars page hold the results to
    "exact_finest": 0.5,     # %: the exact case's crest-height error at dr = 0.005 m (issue 15)
    "exact_order": 1.0,      # its observed order of accuracy, at least (issue 15)
    "exact_celerity": 0.5,   # %: its celerity error at dr = 0.01 m (issue 15)
    "rigid": 1.0,            # %: the rigid case's crest-height error against (25) at dr = 0.01 m (issue 15)
    "porous": 1.5,           # %: the porous case's height error against (27) at dr = 0.01 m (issue 15)
    "profile_rms": 0.071 / 2,  # a: the rigid case's profile RMS at 1.2 s, half the 0.071 a before shifting (issue 15)
    "ppe_finest": 12.0,      # PPE iterations a step at dr = 0.005 m, on average (issue 15)
    "still_speed": 5e-3,     # m/s: max |u| after 1 s of still water, flat or sloping bed (issues 15, 18)
    "bed_pressure": 2.0,     # %: the still tank's bed pressure from ρ0 g d (issue 15)
    "volume": 1.0,           # %: the water's volume Σ m/ρ from its start (issues 15, 16)
    "liu_rms": 0.01,         # m: RMS from Liu et al.'s measured surface at each time, finest spacing (issue 16)
    "paddle_height": 3.0,    # %: the paddle's wave at the gauges against H, dr = 0.01 m (issue 18)
    "paddle_celerity": 1.0,  # %: its celerity against √(g(d + H)), dr = 0.01 m (issue 18)
    "runup": 10.0,           # %: R against Synolakis's law at the finest spacing run (issue 18)
}


def run_file(name):
    path = RESULTS / "runs" / f"{name}.nc"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: missing; run the workflow first")
    return path


def summary(name):
    return json.loads((RESULTS / "summaries" / f"{name}.json").read_text())


def speed_after(ds, t=1.0):
    """The fastest fluid particle of a run's samples from t on (m/s): still water's speed "after
    1 s", which BARS["still_speed"] bounds."""
    return float(ds["max_speed"].values[ds["sample_time"].values >= t - 1e-9].max())


def liu_by_spacing():
    """Liu et al.'s dam break at each spacing run (the case and the sweep `pores_dr`), coarsest
    first: dr, status, wall time and the RMS difference from the measurement at each time (cm)."""
    import pandas as pd

    rows = []
    for name in ["porous_dam_break"] + sorted(p.stem for p in (RESULTS / "runs").glob("pores_dr__porous_dam_break__*.nc")):
        s = summary(name)
        row = {"dr": s["scene"]["numerics"]["dr"], "status": s["status"], "wall_seconds": s["wall_seconds"],
               "water_volume_change_percent": s["water_volume_change_percent"]}
        row.update({f"rms_cm_{float(t):g}s": 100 * c["rms"] for t, c in sorted(s.get("measured_surface", {}).items())})
        rows.append(row)
    return pd.DataFrame(rows).sort_values("dr", ascending=False)


def finite(value, what):
    """The value, or an error naming it if it is not a finite number."""
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{what} is {value}")
    return value


def glue_number(name, value, what=None):
    """Glue a finite number into the text (as a plain float, which the text formats)."""
    glue(name, finite(value, what or name), display=False)


HEADERS = {  # column: header with its units
    "case": "case", "run": "run", "status": "status", "shifting": "shifting", "job": "job", "value": "value",
    "dr": "dr (m)", "particles": "particles", "wall_seconds": "wall time (s)", "seconds": "time (s)",
    "push_peak_error_percent": "largest push from the Euler equations' (%)",
    "push_rms": "push from the Euler equations', RMS over the reflection (N/m)",
    "particle_steps_per_second": "particle-steps/s", "error_percent": "height error (%)",
    "celerity_error_percent": "celerity error (%)", "interface_model": "interface model",
    "interface_width": "B (m)", "tolerance": "PPE tolerance (relative residual)",
    "error %": "height error (%)", "celerity error %": "celerity error (%)", "wall s": "wall time (s, one core)",
    "PPE its": "PPE iterations a step", "max Courant": "max Courant number",
    "over the walls m": "over the walls' top (m)", "first symptom": "first symptom",
    "rms_cm": "RMS(simulated − measured) (cm)", "within_bar": "≤ 1.0 cm", "law": "friction law", "alpha": "α",
    "beta": "β", "bed_decay": "bed's N", "grain_diameter": "D50 (m)", "mean_rms_cm": "mean RMS (cm)",
    "max_rms_cm": "largest RMS (cm)",
    **{f"rms_cm_{t:g}s": f"RMS at {t:g} s (cm)" for t in (0.35, 0.75, 1.15, 1.55, 1.95)},  # Liu et al.'s times
    **{f"crest_at_{x:g}": f"crest / H at x = {x:g} m" for x in (1.5, 2.0, 2.5, 3.0)},  # the paddle's gauges
    "window_ratio": "crest / reference where the window ends", "last_x": "track's end x (m)",
    "last_ratio": "crest / reference there",
    "dt": "Δt (s)", "dt_max": "Δt cap (s)", "mean_dt": "mean Δt (s)", "height_error_percent_max": "largest height error (%)", "peak": "highest crest / H",
    "peak_x": "at x (m)",
    "time": "t (s)", "profile_rms_over_a": "RMS(η − (25)) / a", "steps": "steps", "steps above (21)": "steps above (21)", "wall contacts": "wall contacts (particle-steps)",
    "sweep": "sweep", "profile_rms": "profile RMS at 1.2 s / a", "ppe_iterations": "PPE iterations a step",
    "submerged_surface": "flagged > 3 dr deep (most)", "water_volume_change_percent": "volume change (%)",
    "points": "spacings", "initial_height_ratio": "H(0)/H_ref", "crest_cells": "a / dr",
    "whole_crest_points": "spacings with a/dr whole", "order_whole_crest": "p over those",
    "order_whole_crest_error": "± p over those", "monotone": "falls at every refinement", "order": "observed order p",
    "order_error": "± p (standard error)", "height_ratio_limit": "H/H_ref as dr → 0 (Richardson)",
    "height_ratio_limit_error": "± (from ± p)", "courant": "C", "front_rms": "front RMS of Z = x/a",
    "keeps_bar": "keeps its bar", "gauge": "gauge x (m)", "arrival": "crest arrival (s)",
    "height_ratio": "crest / H", "height_over_depth": "H / d", "height_over_dr": "H / dr", "cot_beta": "cot β",
    "runup_over_depth": "R / d", "law_over_depth": "R / d, Synolakis", "runup_error_percent": "R against the law (%)",
    "runup_over_dr": "R / dr", "peak_over_depth": "greatest sample / d", "peak_error_percent": "greatest sample against the law (%)", "initial_condition_ratio": "crest / a, wave from (25)-(26)", "richardson_order": "p of the extrapolation (the exact case's)",
    "depth_band_cm": "still water depth (cm)", "rms_speed_mm_s": "RMS speed (mm/s)",
    "max_speed_mm_s": "largest speed (mm/s)", "within_5_mm_s": "≤ 5 mm/s",
    "A": "shifting coefficient A",
    "flow_error_percent": "height error against the potential flow (%)", "flow_ratio": "H / H_flow (mean)",
    "flow_celerity_error_percent": "celerity against the potential flow's (%)",
    "issue": "issue", "check": "check", "bar": "bar", "measured": "measured", "met": "met", "page": "page",
}


def show_table(frame, digits=4, caption=None):
    """Display a DataFrame as an HTML table, its headers with units (HEADERS), numbers to ``digits``
    significant figures; wider than the page, it scrolls sideways instead of being cut."""
    from IPython.display import HTML, display

    unknown = [c for c in frame.columns if c not in HEADERS]
    if unknown:
        raise KeyError(f"no header with units for the columns {unknown} (book_data.HEADERS)")
    html = frame.rename(columns=HEADERS).to_html(
        index=False, border=0, na_rep="–", classes="isph-table",
        float_format=lambda v: f"{v:.{digits}g}")
    title = f"<p><b>{caption}</b></p>" if caption else ""
    display(HTML(f'{title}<div class="isph-table-scroll" style="overflow-x: auto; max-width: 100%">{html}</div>'))


def readable_log_axis(axis):
    """Label a log axis in plain numbers at 10^k, or at 1, 2 and 5 × 10^k, or at every
    n × 10^k: the first of these that puts two labels in view. Minor ticks stay unlabelled:
    matplotlib's own labels of a short log axis (2×10⁰ 3×10⁰ ...) run into each other, and with
    fewer than two major ticks in view it falls back to linear ticks (0.0225 0.025 ...)."""
    import numpy as np
    from matplotlib.ticker import FixedLocator, FuncFormatter, NullFormatter

    low, high = sorted(axis.get_view_interval())
    decades = 10.0 ** np.arange(np.floor(np.log10(low)), np.ceil(np.log10(high)) + 1)
    for subs in ((1,), (1, 2, 5), range(1, 10)):
        ticks = [d * s for d in decades for s in subs if low * (1 - 1e-9) <= d * s <= high * (1 + 1e-9)]
        if len(ticks) >= 2:
            break
    axis.set_major_locator(FixedLocator(ticks))
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    axis.set_minor_formatter(NullFormatter())


def say(text):
    """One line of a page's computed text, as a paragraph that wraps (print's monospaced lines are
    cut at the page's edge); leading spaces indent it."""
    from html import escape

    from IPython.display import HTML, display

    indent = (len(text) - len(text.lstrip(" "))) / 2
    display(HTML(f'<p class="isph-say" style="margin: 0.2em 0 0.2em {indent:g}em">'
                 f'{escape(text.strip(), quote=False)}</p>'))
