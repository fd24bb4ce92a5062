"""Compiled kernels on CSR matrices shared by the pressure solvers."""


from isph.jit import jit, pjit, prange


@pjit
def csr_matvec(indptr, indices, data, x, out):
    """out = A x for A in CSR form."""
    for i in prange(indptr.size - 1):
        s = 0.0
        for k in range(indptr[i], indptr[i + 1]):
            s += data[k] * x[indices[k]]
        out[i] = s


@jit
def dot(a, b):
    """a·b without BLAS (whose idle threads would compete with the Numba threads)."""
    s = 0.0
    for i in range(a.size):
        s += a[i] * b[i]
    return s
