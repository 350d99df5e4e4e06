"""The README's tour as data: its shell lines, the output lines it quotes, and a run of them.

``python -m tests.readme_tour`` runs every shell line of the tour as the test does
and prints each command's output, marking the quoted lines the output no longer
has: after a model change, paste the new figures into the README from it.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "ELISION",
    "Step",
    "Run",
    "tour_section",
    "tour_steps",
    "tour_prose",
    "run_tour",
    "missing_lines",
    "prose_figures",
]

ROOT = Path(__file__).resolve().parents[1]
ELISION = "..."
# commands of the tour that are meant to fail, with their exit code
EXPECTED_EXIT = {"validate tests/broken/closed-tube.yaml": 1}


@dataclass(frozen=True)
class Step:
    """One ``$ `` line of the tour and the output lines the README shows under it."""

    command: str
    quoted: tuple[str, ...]

    @property
    def expected_exit(self) -> int:
        return next((c for k, c in EXPECTED_EXIT.items() if k in self.command), 0)


@dataclass(frozen=True)
class Run:
    """What one command printed."""

    step: Step
    exit_code: int
    stdout: str
    stderr: str


def tour_section(readme: str) -> str:
    """The text of the README's "## A tour" section."""
    start = readme.index("\n## A tour\n")
    end = readme.index("\n## ", start + 1)
    return readme[start:end]


def _console_blocks(section: str) -> list[list[str]]:
    return [b.split("\n") for b in re.findall(r"```console\n(.*?)\n```", section, re.S)]


def tour_steps(readme: str) -> list[Step]:
    """Every shell line of the tour with the output quoted under it, in order."""
    steps: list[Step] = []
    for block in _console_blocks(tour_section(readme)):
        command, quoted = None, []
        for line in block:
            if line.startswith("$ "):
                if command is not None:
                    steps.append(Step(command, tuple(quoted)))
                command, quoted = line[2:], []
            else:
                quoted.append(line)
        if command is not None:
            steps.append(Step(command, tuple(quoted)))
    return steps


def tour_prose(readme: str) -> str:
    """The tour's text outside its console blocks."""
    return re.sub(r"```console\n.*?\n```", "", tour_section(readme), flags=re.S)


def prose_figures(readme: str) -> list[str]:
    """The decimal figures (``0.274``, ``-17.76``) the tour's prose quotes."""
    return re.findall(r"(?<![\w.])-?\d+\.\d+(?![\w.])", tour_prose(readme))


def run_tour(steps: list[Step], workdir: Path) -> list[Run]:
    """Run the steps in ``workdir`` (beside links to designs/, tests/ and .venv/), 80 columns."""
    for name in ("designs", "tests", ".venv"):
        link = workdir / name
        if not link.exists():
            link.symlink_to(ROOT / name)
    env = {**os.environ, "COLUMNS": "80", "NO_COLOR": "1"}
    env.pop("FORCE_COLOR", None)
    runs = []
    for step in steps:
        proc = subprocess.run(
            ["bash", "-c", step.command],
            cwd=workdir,
            env=env,
            capture_output=True,
            text=True,
            timeout=300,
        )
        runs.append(Run(step, proc.returncode, proc.stdout, proc.stderr))
    return runs


def missing_lines(run: Run) -> list[str]:
    """Quoted lines the run did not print, in the README's order.

    Each quoted line must be a whole line of stdout or of stderr, in order
    within its stream; two quoted lines with no ``...`` between them that come
    from the same stream must be adjacent there.
    """
    streams = [run.stdout.rstrip("\n").split("\n"), run.stderr.rstrip("\n").split("\n")]
    cursor = [0, 0]
    last: tuple[int, int] | None = None  # (stream, index) of the previous quoted line
    missing = []
    for line in run.step.quoted:
        if line.strip() == ELISION:
            last = None
            continue
        found = None
        for s, lines in enumerate(streams):
            if last is not None and last[0] == s:
                if last[1] + 1 < len(lines) and lines[last[1] + 1].rstrip() == line.rstrip():
                    found = (s, last[1] + 1)
                    break
                continue
            for i in range(cursor[s], len(lines)):
                if lines[i].rstrip() == line.rstrip():
                    found = (s, i)
                    break
            if found:
                break
        if found is None:
            missing.append(line)
            last = None
            continue
        cursor[found[0]] = found[1] + 1
        last = found
    return missing


def main() -> int:
    readme = (ROOT / "README.md").read_text()
    with tempfile.TemporaryDirectory() as tmp:
        runs = run_tour(tour_steps(readme), Path(tmp))
    bad = 0
    for run in runs:
        print(f"$ {run.step.command}    (exit {run.exit_code})")
        print(run.stdout, end="" if run.stdout.endswith("\n") else "\n")
        print(run.stderr, end="" if run.stderr.endswith("\n") else "\n")
        for line in missing_lines(run):
            bad += 1
            print(f"MISSING from the output: {line}")
    outputs = "\n".join(r.stdout + r.stderr for r in runs)
    for figure in prose_figures(readme):
        if figure not in outputs:
            bad += 1
            print(f"MISSING: the prose figure {figure} is in no output")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
