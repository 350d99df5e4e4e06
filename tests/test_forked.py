"""``forked.run_forked``: tasks in fresh forks, results in order, errors raised, children
reaped; and ``WarningTally.merge``, which joins the tallies of a sweep's segments."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from tubenet_cli.forked import can_fork, run_forked

pytestmark = pytest.mark.skipif(not can_fork(), reason="no os.fork here")


def _children() -> list[str]:
    path = Path(f"/proc/{os.getpid()}/task/{os.getpid()}/children")
    return path.read_text().split() if path.exists() else []


def test_results_come_in_the_tasks_order_from_other_processes():
    def task(k):
        def run():
            time.sleep(0.02 * (5 - k))  # the first ends last
            return k, os.getpid()

        return run

    results = list(run_forked([task(k) for k in range(5)], 3))
    assert [k for k, _ in results] == list(range(5))
    pids = {pid for _, pid in results}
    assert len(pids) == 5 and os.getpid() not in pids  # a fresh child each
    assert _children() == []


def test_every_task_sees_the_parent_as_it_was():
    state = {"n": 0}

    def bump():
        state["n"] += 1  # in the child's copy only
        return state["n"]

    assert list(run_forked([bump] * 4, 2)) == [1, 1, 1, 1]
    assert state["n"] == 0


def test_the_first_error_in_order_is_raised_and_the_others_stopped():
    def fails(message, delay):
        def run():
            time.sleep(delay)
            raise ValueError(message)

        return run

    def slow():
        time.sleep(30)

    tasks = [lambda: 0, fails("second", 0.2), fails("third", 0.0), slow]
    got = []
    started = time.monotonic()
    with pytest.raises(ValueError, match="second"):
        for value in run_forked(tasks, 4):
            got.append(value)
    assert got == [0]
    assert time.monotonic() - started < 10  # the sleeping child was killed, not waited for
    assert _children() == []


def test_a_child_that_dies_is_an_error():
    def dies():
        os._exit(3)

    with pytest.raises(RuntimeError, match="exit status 3"):
        list(run_forked([lambda: 1, dies], 2))
    assert _children() == []


def test_a_caller_that_stops_early_stops_the_children():
    def slow():
        time.sleep(30)

    results = run_forked([lambda: 1, slow, slow], 3)
    assert next(results) == 1
    results.close()
    assert _children() == []


def test_a_large_result_comes_back_whole():
    big = list(range(300_000))  # several MB pickled: more than a pipe holds
    assert list(run_forked([lambda: big, lambda: big[::-1]], 2)) == [big, big[::-1]]


def test_an_unpicklable_error_comes_back_as_its_text():
    class Local(Exception):  # a local class does not pickle
        pass

    def fails():
        raise Local("local trouble")

    with pytest.raises(RuntimeError, match="Local: local trouble"):
        list(run_forked([fails, lambda: 1], 2))


def test_merged_tallies_are_the_tally_of_the_whole():
    import pickle

    from tubenet_cli.design.loader import load_design
    from tubenet_cli.mechanics.roll_up import roll_up
    from tubenet_cli.network.predict import predict_network
    from tubenet_cli.network.warning_report import WarningTally, run_warnings

    design = load_design(Path(__file__).resolve().parents[1] / "designs" / "grab-release.yaml")
    prediction = roll_up(predict_network(design), design)
    states = prediction.states
    halves = []
    for part in (states[:5], states[5:11], states[11:]):
        tally = WarningTally(prediction.warnings)
        for state in part:
            tally.add(state)
        halves.append(pickle.loads(pickle.dumps(tally)))  # as a child sends it
    merged = WarningTally(prediction.warnings)
    for tally in halves:
        merged.merge(tally)
    expected = run_warnings(prediction)
    assert len(expected) >= 3  # warnings that hold over parts of the sweep
    assert merged.entries() == expected


def test_no_task_starts_further_ahead_than_asked(tmp_path):
    def task(k):
        def run():
            (tmp_path / f"started-{k}").write_text("")
            time.sleep(0.3 if k == 0 else 0.0)  # the first is slow: the others wait
            return k

        return run

    results = run_forked([task(k) for k in range(6)], 4, ahead=2)
    assert next(results) == 0
    started = sorted(p.name for p in tmp_path.iterdir())
    assert started[:2] == ["started-0", "started-1"]
    assert "started-3" not in started  # 0 not taken while it ran: 2 and beyond waited
    results.close()


def test_meanwhile_runs_here_once_the_first_children_are_started(tmp_path):
    seen = {"calls": 0}

    def work():
        seen["calls"] += 1
        seen["imported"] = True  # what the children started after it see

    def task(k):
        def run():
            time.sleep(0.05)
            return k, "imported" in seen

        return run

    got = list(run_forked([task(k) for k in range(4)], 2, meanwhile=work))
    assert seen["calls"] == 1
    assert [k for k, _ in got] == [0, 1, 2, 3]
    assert [saw for _, saw in got] == [False, False, True, True]  # two before it, two after


def test_a_forked_task_gives_its_result_when_asked():
    from tubenet_cli.forked import Forked

    started = time.monotonic()
    task = Forked(lambda: (time.sleep(0.2), os.getpid())[1])
    assert time.monotonic() - started < 0.15  # begun, not waited for
    pid = task.result()
    assert pid != os.getpid() and task.result() == pid  # asked again: the same
    assert _children() == []


def test_a_forked_task_raises_when_asked_and_stops_when_let_go():
    from tubenet_cli.forked import Forked

    def fails():
        raise ValueError("no such check")

    failing = Forked(fails)
    with pytest.raises(ValueError, match="no such check"):
        failing.result()
    slow = Forked(lambda: time.sleep(30))
    slow.stop()
    assert _children() == []
