"""The rolled states of a long sweep replayed alone (issue 24): CPU seconds, to ~1 %.

``python bench/rolled_replay.py record FILE [STEPS]`` runs ``predict --json`` of the
``sweep_stages`` design (default 10 000 steps) in this process and keeps, in FILE (a
pickle, ~60 MB for 10 000 steps), every call of ``roll_up._rolled`` (the state, its
drawn sheets, radii and guessed limits, whether it continued from the last rolled chain)
and what it returned (its fields' bits), and every call of ``closing_limits`` with its
answer. ``python bench/rolled_replay.py replay FILE [ROUNDS]`` then makes them again, in
order, from the seams' state the sweep started with: ``_rolled`` (each from the chain the
replay's last one returned, as the sweep did) and ``closing_limits`` alone, each ROUNDS
times (default 5; gc off, as the CLI runs), and prints the CPU seconds of each round and
how many answers have the recorded bits. The pipeline's stages (``sweep_stages.py``)
vary by 5 % or more on a loaded machine; these replays by about 1 %, so a change of a
few microseconds a rolled state shows (record with one tree, replay with each: a tree
whose answers are not the recorded bits says so).
"""

from __future__ import annotations

import copy
import dataclasses
import gc
import pickle
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

import sweep_stages  # noqa: E402

from tubenet_cli.cli import predict_cmd  # noqa: E402
from tubenet_cli.design.loader import load_design  # noqa: E402
from tubenet_cli.mechanics import roll_up  # noqa: E402
from tubenet_cli.mechanics.neighbour_limits import closing_limits  # noqa: E402


def bits(value):
    """``value`` as nested tuples of bytes and hex floats: equal iff every field's bits are."""
    if isinstance(value, np.ndarray):
        return ("array", value.dtype.str, value.shape, value.tobytes())
    if isinstance(value, float):
        return ("float", value.hex())
    if isinstance(value, np.generic):
        return ("scalar", value.dtype.str, value.tobytes())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = dataclasses.fields(value)
        return (type(value).__name__, *(bits(getattr(value, f.name)) for f in fields))
    if isinstance(value, tuple | list):
        return (type(value).__name__, *map(bits, value))
    if isinstance(value, dict):
        return ("dict", *((k, bits(v)) for k, v in value.items()))
    return value


def record(path: Path, steps: int) -> None:
    """Run the sweep once, keeping every ``_rolled`` and ``closing_limits`` call."""
    rolled, limits, start = [], [], []
    made, limit = roll_up._rolled, roll_up.closing_limits

    def closing(design, state, sheets=None, near=None, held=None):
        out = limit(design, state, sheets, near, held)
        near_l = None if near is None else np.asarray(near, float).tolist()
        limits.append((state, sheets, near_l, out.tobytes()))
        return out

    def one(design, state, first=None, previous=None, sheets=None, near=None, radii=None,
            profiles=None, held=None, dense=False):  # fmt: skip
        if sheets is None:  # drawn here, kept: the replay draws none
            sheets = roll_up.state_sheets(design, state, profiles)
        if not start:
            start.append(copy.deepcopy(held))
        out = made(design, state, first, previous, sheets, near, radii, profiles, held, dense)
        near_c = None if near is None else np.array(near, float)
        rolled.append((state, first, previous is None, sheets, near_c, radii, dense,
                       pickle.dumps(bits(out[0]))))  # fmt: skip
        return out

    roll_up._rolled, roll_up.closing_limits = one, closing
    try:
        with tempfile.TemporaryDirectory() as folder:
            design = load_design(sweep_stages.sweep_design(steps, Path(folder)))
        body, _ = predict_cmd._streamed(design, None, "json", len(design.pressures), "rod", False)
        for _ in body:
            pass
    finally:
        roll_up._rolled, roll_up.closing_limits = made, limit
    with path.open("wb") as f:  # one pickle: the arrays shared between calls stay shared
        pickle.dump((design, start[0] if start else {}, rolled, limits), f)
    print(f"{len(rolled)} rolled states, {len(limits)} closing limits -> {path}")


def replay(path: Path, rounds: int) -> None:
    """Make the recorded calls again, ``rounds`` times each; print CPU s and bit checks."""
    with path.open("rb") as f:
        design, start, rolled, limits = pickle.load(f)
    gc.disable()
    for name in ("_rolled", "closing_limits"):
        times, same = [], 0
        for _ in range(rounds):
            held = copy.deepcopy(start)
            outs: list = []
            clock = time.process_time()
            if name == "_rolled":
                previous = None
                for state, first, fresh, sheets, near, radii, dense, _ in rolled:
                    made = roll_up._rolled(design, state, first, None if fresh else previous,
                                           sheets, near, radii, None, held, dense)  # fmt: skip
                    previous = made[1]
                    outs.append(made[0])
            else:
                for state, sheets, near, _ in limits:
                    outs.append(closing_limits(design, state, sheets, near, held))
            times.append(time.process_time() - clock)
            if name == "_rolled":
                same = sum(
                    pickle.dumps(bits(o)) == r[-1] for o, r in zip(outs, rolled, strict=True)
                )
            else:
                same = sum(o.tobytes() == r[-1] for o, r in zip(outs, limits, strict=True))
        count = len(rolled if name == "_rolled" else limits)
        shown = " ".join(f"{t:.3f}" for t in times)
        print(f"{name}: CPU s {shown}, min {min(times):.3f}; {same} of {count} the recorded bits")


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] not in ("record", "replay"):
        sys.exit(__doc__)
    if sys.argv[1] == "record":
        record(Path(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 10_000)
    else:
        replay(Path(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) > 3 else 5)
