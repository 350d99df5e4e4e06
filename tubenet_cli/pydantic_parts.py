"""pydantic's plugin loader without ``importlib.metadata`` while plugins are switched off.

pydantic asks ``pydantic.plugin._loader.get_plugins()`` when it builds a model's
validator; that module imports ``importlib.metadata`` (with ``email``, ``zipfile``,
``socket``, ...: 10 ms of every command that reads a design, issue 24) only to scan the
installed distributions' entry points, which it skips when ``PYDANTIC_DISABLE_PLUGINS``
is ``__all__``, ``1`` or ``true`` (documented; ``cli.run`` sets ``__all__`` unless the
variable is given). :func:`skip_plugin_scan` (``design.quantities`` calls it, before any
design model is built) installs a stand-in for that module whose
``get_plugins`` answers ``()`` exactly then, as the real one does; at any other value,
and for any other name asked of it, the real module is imported in its place and answers.
"""

from __future__ import annotations

import importlib
import os
import sys
import types
from typing import Any

__all__ = ["skip_plugin_scan", "LOADER"]

LOADER = "pydantic.plugin._loader"
_OFF = ("__all__", "1", "true")  # the values at which pydantic's get_plugins returns ()


def _real() -> types.ModuleType:
    """The real loader, imported in the stand-in's place."""
    if isinstance(sys.modules.get(LOADER), _StandIn):
        del sys.modules[LOADER]
    return importlib.import_module(LOADER)


def _get_plugins() -> Any:
    if os.environ.get("PYDANTIC_DISABLE_PLUGINS") in _OFF:
        return ()
    return _real().get_plugins()


class _StandIn(types.ModuleType):
    """``pydantic.plugin._loader`` while plugins are off: ``get_plugins`` only."""

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__"):  # the import system's questions (``__path__``...)
            raise AttributeError(name)
        return getattr(_real(), name)


def skip_plugin_scan() -> bool:
    """Install the stand-in (True) unless the real loader is imported already or the
    plugins are not switched off (False: nothing done)."""
    if LOADER in sys.modules or os.environ.get("PYDANTIC_DISABLE_PLUGINS") not in _OFF:
        return False
    stand_in = _StandIn(LOADER, __doc__)
    stand_in.get_plugins = _get_plugins  # type: ignore[attr-defined]
    sys.modules[LOADER] = stand_in
    return True
