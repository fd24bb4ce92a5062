"""Checkpoints of a run in progress, so that ``isph run --resume`` can carry on after a kill.

A checkpoint is the whole time-loop state (particles, the pressure solver's warm start and AMG
hierarchy, the loop's counters), pickled beside the NetCDF file as ``<file>.checkpoint``. It is
written to a temporary name and renamed, so a kill never leaves half a checkpoint; it is removed
when the run ends, complete or failed.
"""

import os
import pickle
from pathlib import Path


def checkpoint_path(output):
    output = Path(output)
    return output.with_name(output.name + ".checkpoint")


def save(output, loop):
    path = checkpoint_path(output)
    partial = path.with_name(path.name + ".partial")
    with open(partial, "wb") as f:
        pickle.dump(loop, f, protocol=pickle.HIGHEST_PROTOCOL)
        f.flush()
        os.fsync(f.fileno())
    os.replace(partial, path)


def load(output):
    """The loop saved by `save`, or None when there is no checkpoint."""
    path = checkpoint_path(output)
    if not path.is_file():
        return None
    with open(path, "rb") as f:
        return pickle.load(f)


def remove(output):
    checkpoint_path(output).unlink(missing_ok=True)
