"""LAPACK routines of scipy (``dgbsv``, ``dgtsv``, ``dptsv``, ``dpbtrf``), loaded cheaply.

``scipy.linalg.get_lapack_funcs("gbsv")`` returns the ``dgbsv`` of scipy's compiled
wrapper ``scipy.linalg._flapack``; importing it that way (or ``from scipy.linalg.lapack
import dgtsv``) runs the ``scipy.linalg`` package's ``__init__`` (0.1-0.3 s of imports on
this machine: a quarter of a 200-point ``tubenet section --direct``, issue 12; of every
``tubenet load``, issue 24). :func:`routine` loads the same extension module directly
(the same function objects, checked by ``tests/cli/test_lazy_startup.py``) and falls back
to ``scipy.linalg`` if scipy's files are not laid out as expected.
"""

from __future__ import annotations

import importlib.machinery
import importlib.util
import sys
from functools import lru_cache
from types import ModuleType
from typing import Any

import numpy as np

__all__ = ["gbsv", "routine"]

_EXT_SUFFIXES = tuple(importlib.machinery.EXTENSION_SUFFIXES)


@lru_cache(maxsize=8)
def routine(name: str) -> Any:
    """The double-precision LAPACK routine ``name`` (``"gbsv"``, ``"gtsv"``...) of scipy's
    wrapper, called as scipy's own (``dgbsv(kl, ku, ab, b, overwrite_ab=...)``)."""
    try:
        return getattr(_flapack(), f"d{name}")
    except (ImportError, OSError, StopIteration, AttributeError):
        from scipy.linalg import get_lapack_funcs

        return get_lapack_funcs(name, dtype=np.float64)


@lru_cache(maxsize=1)
def gbsv() -> Any:
    """LAPACK ``dgbsv``: ``gbsv(kl, ku, ab, b, overwrite_ab=...)`` as in scipy."""
    return routine("gbsv")


@lru_cache(maxsize=1)
def _flapack() -> ModuleType:
    import os

    name = "scipy.linalg._flapack"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec("scipy")  # locates scipy without importing it
    if spec is None or spec.origin is None:
        raise ImportError("scipy not found")
    folder = os.path.join(os.path.dirname(spec.origin), "linalg")
    # the names glob("_flapack*") matched, without glob and fnmatch (start-up)
    names = sorted(f for f in os.listdir(folder) if f.startswith("_flapack"))
    path = next(os.path.join(folder, f) for f in names if f.endswith(_EXT_SUFFIXES))
    loader = importlib.machinery.ExtensionFileLoader(name, path)
    module_spec = importlib.util.spec_from_file_location(name, path, loader=loader)
    if module_spec is None:
        raise ImportError(name)
    module = importlib.util.module_from_spec(module_spec)
    loader.exec_module(module)
    return module
