"""How fast this machine runs Python now, alone and two at once (issue 24's context).

``python bench/machine_speed.py`` times a fixed pure-Python loop (6 million additions of
squares, no allocation) in one forked process, then in two at once, and prints each
process's CPU seconds. On a shared virtual machine both figures move from minute to
minute: the same loop has taken 0.24 s and 0.52 s alone within an hour on the 2-core
machine of session 10, and two at once have taken 0.24 + 0.37 s (the second core slower)
as well as 0.25 + 0.30 s. The benchmarks' wall and CPU times scale with the first figure;
the speed-up of work split over the cores (a dense sweep's segments) with the ratio of the
two. ``issue24_bench.py`` prints this line before and after its table.
"""

from __future__ import annotations

import os
import pickle
import sys
import time

LOOP = 6_000_000


def _work() -> float:
    start = time.process_time()
    total = 0
    for i in range(LOOP):
        total += i * i
    return time.process_time() - start


def _forked(count: int) -> list[float]:
    """The loop's CPU seconds in ``count`` forked processes run at once."""
    pipes = []
    for _ in range(count):
        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:
            os.close(read)
            os.write(write, pickle.dumps(_work()))
            os._exit(0)
        os.close(write)
        pipes.append((read, pid))
    out = []
    for read, pid in pipes:
        with os.fdopen(read, "rb") as handle:
            out.append(pickle.loads(handle.read()))
        os.waitpid(pid, 0)
    return out


def loop_alone() -> float:
    """The loop's CPU seconds, alone (in a forked process where there is ``os.fork``)."""
    return _forked(1)[0] if hasattr(os, "fork") else _work()


def speed_line() -> str:
    """One line: the loop alone, and two at once (CPU s of each)."""
    if not hasattr(os, "fork"):
        return f"machine speed: the loop alone {_work():.3f} s CPU"
    alone = _forked(1)[0]
    pair = sorted(_forked(2))
    return (
        f"machine speed: the loop alone {alone:.3f} s CPU; "
        f"two at once {pair[0]:.3f} + {pair[1]:.3f} s"
    )


def main() -> int:
    print(speed_line())
    return 0


if __name__ == "__main__":
    sys.exit(main())
