"""The options of every compiled kernel of the package, in one place (model layer, so that any layer may use it).

``jit``: ``numba.njit(cache=..., error_model="numpy")``, IEEE arithmetic (no ``fastmath``).  The
``"numpy"`` error model gives IEEE inf or NaN for a division by zero instead of a Python exception,
which keeps the branch of the default model out of the loops (see :mod:`drillstring._kernels`).
``DRILLSTRING_NUMBA_CACHE=0`` compiles afresh instead of loading the on-disk cache.
"""

from __future__ import annotations

import functools
import os

from numba import njit

CACHE = os.environ.get("DRILLSTRING_NUMBA_CACHE", "1") != "0"
jit = functools.partial(njit, cache=CACHE, error_model="numpy")
