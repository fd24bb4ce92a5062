"""JIT options in one place.

Every Numba kernel of the package is decorated with `jit` (serial) or `pjit` (parallel over
particles, gather-only loops, so results do not depend on the thread schedule). Compiled code is
cached on disk (`cache=True`). Set ``NUMBA_DISABLE_JIT=1`` to run the kernels as plain Python when
debugging.

The gather loops index through unsigned integers, ``for k in range(np.uint64(ptr[i]),
np.uint64(ptr[i + 1]))`` and ``j = np.uint32(nbr[k])``: on a signed index Numba tests for a
negative value and wraps it round, on every access, and that test keeps LLVM from vectorising the
loop (about twice as fast unsigned: README, Speed).
"""

from numba import njit, prange  # noqa: F401  (prange is re-exported for the kernels)

jit = njit(cache=True, error_model="numpy")
pjit = njit(cache=True, parallel=True, error_model="numpy")
