"""The film's dense and sparse linear algebra on one BLAS thread.

A film solve makes thousands of small BLAS calls: SuperLU's triangular solves with a few
right-hand sides (the low-rank set updates, the coefficients), its supernodal updates, the
dense products of the Sherman–Morrison–Woodbury corrections. OpenBLAS splits each of them over
its threads, and on a machine whose other core is busy (two workflow jobs, or a neighbour) the
threads wait for each other: a SuperLU solve with 20 right-hand sides at 2 880 unknowns took
23 ms on two threads against 2 ms on one (wall; measured, docs/performance.md), and the
waiting threads spin, so the CPU time doubles besides. ``one_blas_thread`` holds the BLAS
libraries numpy and scipy loaded to one thread while a film is solved.
"""

from __future__ import annotations

from contextlib import AbstractContextManager
from functools import lru_cache

from threadpoolctl import ThreadpoolController


@lru_cache(maxsize=1)
def _controller() -> ThreadpoolController:
    # finding the loaded libraries takes about 10 ms: once per process
    return ThreadpoolController()


def one_blas_thread() -> AbstractContextManager:
    """A context in which the BLAS libraries use one thread (the previous limits restored on
    exit)."""
    return _controller().limit(limits=1, user_api="blas")
