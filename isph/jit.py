"""JIT options in one place.

Every Numba kernel of the package is decorated with `jit` (serial) or `pjit` (parallel over
particles, gather-only loops, so results do not depend on the thread schedule). Compiled code is
cached on disk (`cache=True`). Set ``NUMBA_DISABLE_JIT=1`` to run the kernels as plain Python when
debugging.
"""

from numba import njit, prange  # noqa: F401  (prange is re-exported for the kernels)

jit = njit(cache=True, error_model="numpy")
pjit = njit(cache=True, parallel=True, error_model="numpy")
