"""The regression benchmark (tests/regression.py): every scene and switch, stepped afresh, ends
where the stored benchmark says, bit for bit on the BLAS kernels and the processor
that wrote it."""

import numpy as np
import pytest

from regression import FIELDS, STORE, cases, compute, machine

CASES = cases()


def test_every_case_has_a_stored_benchmark_and_no_other():
    assert sorted(p.stem for p in STORE.glob("*.npz")) == sorted(CASES), \
        "refresh it: python tests/regression.py"


@pytest.mark.parametrize("name", sorted(CASES))
def test_same_as_the_stored_benchmark(name):
    path = STORE / f"{name}.npz"
    if not path.is_file():
        pytest.fail(f"{path.name}: missing; refresh it: python tests/regression.py")
    stored, now = np.load(path), compute(*CASES[name])
    assert now["dr"] == stored["dr"]
    if str(stored["machine"]) == machine():
        assert np.array_equal(now["ppe_iterations"], stored["ppe_iterations"])
        for field in FIELDS:
            assert np.array_equal(now[field], stored[field]), (
                f"{field} differs by up to {np.max(np.abs(now[field] - stored[field])):.3g}: if the numerics "
                "changed on purpose, refresh it (python tests/regression.py) and say why in the commit")
        return
    # Other BLAS kernels or another processor round otherwise. Two of this benchmark's runs on one and
    # on two BLAS threads end apart by up to 4e-16 m, 2e-14 m/s and 5e-10 Pa; a flipped iteration
    # of the pressure solve moves the fields by its tolerance at most, so that bounds them.
    assert np.max(np.abs(now["ppe_iterations"] - stored["ppe_iterations"])) <= 1
    for field in FIELDS:
        scale = np.ptp(stored[field]) or 1.0
        assert np.max(np.abs(now[field] - stored[field])) <= stored["tolerance"] * scale, field
