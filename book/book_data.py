"""What every page needs: where the results are, and checks that refuse NaN or missing data."""

import json
import math
import os
from pathlib import Path

from myst_nb import glue

RESULTS = Path(os.environ.get("ISPH_RESULTS", Path(__file__).resolve().parent.parent / "results"))


def run_file(name):
    path = RESULTS / "runs" / f"{name}.nc"
    if not path.is_file():
        raise FileNotFoundError(f"{path}: missing; run the workflow first")
    return path


def summary(name):
    return json.loads((RESULTS / "summaries" / f"{name}.json").read_text())


def finite(value, what):
    """The value, or an error naming it if it is not a finite number."""
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{what} is {value}")
    return value


def glue_number(name, value, what=None):
    """Glue a finite number into the text (as a plain float, which the text formats)."""
    glue(name, finite(value, what or name), display=False)
