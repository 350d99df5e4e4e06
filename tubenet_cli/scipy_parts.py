"""Submodules of ``scipy.optimize`` without its ``__init__`` until something else is asked for.

``tubenet design`` needs three functions of ``scipy.optimize``: ``least_squares`` (the
search), ``nnls`` and the C routine of SLSQP (the roll-up). Importing any of them runs
``scipy.optimize``'s ``__init__`` first, which imports every solver scipy has (``shgo``
brings ``scipy.spatial``, ``linprog`` HiGHS and ``scipy.fft``, and ``scipy.special`` its
array-API wrappers): 0.06-0.1 s of CPU of a 1.4 s J-finger design, for nothing (issue 24).

:func:`optimize_module` installs ``scipy.optimize`` as a package whose ``__init__`` runs
when it is first asked for a name it does not have, other than a submodule's (PEP 562
``__getattr__``/``__dir__``, as scipy makes its own subpackages lazy): its submodules import
as in any package, and the first ``scipy.optimize.minimize``, ``from scipy.optimize import
brentq`` or ``dir(scipy.optimize)`` runs the real ``__init__`` in that same module, which
finds the submodules loaded, so every function is the one it would be. The one name the
submodules used here take from the package itself, ``OptimizeResult``, is set first.
Only for the scipy versions this was checked on (``CHECKED``; ``tests/test_scipy_parts.py``:
the same objects, the same names once the package is used, nothing else imported by a
search and a roll-up); with any other version, with ``scipy.optimize`` imported already,
or if anything fails, the ordinary import.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from typing import Any

__all__ = ["optimize_module", "CHECKED"]

CHECKED = ((1, 16), (1, 18))
"""scipy versions [from, to) whose ``scipy.optimize`` submodules load without its ``__init__``."""

_PACKAGE = "scipy.optimize"


def _checked_version() -> bool:
    import scipy

    try:
        major, minor = (int(x) for x in scipy.__version__.split(".")[:2])
    except ValueError:
        return False
    return CHECKED[0] <= (major, minor) < CHECKED[1]


def _install() -> None:
    """``scipy.optimize`` in ``sys.modules``, its ``__init__`` not run yet (module doc)."""
    spec = importlib.util.find_spec(_PACKAGE)
    if spec is None or spec.loader is None or spec.submodule_search_locations is None:
        raise ImportError(f"{_PACKAGE} is not a package here")
    package = importlib.util.module_from_spec(spec)
    ready = [False]  # False while OptimizeResult is fetched: nothing else may be asked

    def run_init() -> None:
        for hook in ("__getattr__", "__dir__"):
            vars(package).pop(hook, None)  # the real __init__'s own (if any) take over
        try:
            spec.loader.exec_module(package)  # type: ignore[union-attr]
        except BaseException:
            sys.modules.pop(_PACKAGE, None)
            raise

    def __getattr__(name: str) -> Any:
        if not ready[0] or importlib.util.find_spec(f"{_PACKAGE}.{name}") is not None:
            raise AttributeError(name)  # a submodule: the import system loads it
        run_init()
        return getattr(package, name)

    def __dir__() -> list[str]:
        run_init()
        return sorted(vars(package))

    setattr(package, "__getattr__", __getattr__)  # noqa: B010 - module hooks (PEP 562)
    setattr(package, "__dir__", __dir__)  # noqa: B010
    before = set(sys.modules)
    sys.modules[_PACKAGE] = package
    try:
        result = importlib.import_module(f"{_PACKAGE}._optimize").OptimizeResult
        setattr(package, "OptimizeResult", result)  # noqa: B010 - what the submodules import
    except BaseException:
        for name in set(sys.modules) - before:  # forgotten: the ordinary import reloads them
            if name == _PACKAGE or name.startswith(f"{_PACKAGE}."):
                del sys.modules[name]
        raise
    ready[0] = True


def optimize_module(name: str) -> Any:
    """The submodule ``scipy.optimize.<name>`` (``"_lsq.least_squares"``, ``"_nnls"``...),
    imported without running ``scipy.optimize``'s ``__init__`` where possible (module doc)."""
    full = f"{_PACKAGE}.{name}"
    if full in sys.modules:
        return sys.modules[full]
    if _PACKAGE not in sys.modules and _checked_version():
        try:
            _install()
        except Exception:  # noqa: BLE001 - anything unexpected: the ordinary import
            pass
    return importlib.import_module(full)
