"""The pre-commit hooks find tubenet designs anywhere and skip other YAML files."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import yaml
from click.testing import CliRunner

from tubenet_cli.cli import main

ROOT = Path(__file__).resolve().parents[2]
HOOKS = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())


def run_hook(hook, files):
    """As pre-commit does: the entry, then the staged file names."""
    args = shlex.split(hook["entry"])
    assert args[0] == "tubenet"
    return CliRunner().invoke(main, [*args[1:], *map(str, files)])


def test_hooks_see_every_yaml_file():
    assert {h["id"] for h in HOOKS} == {
        "tubenet-validate",
        "tubenet-validate-strict",
        "tubenet-targets",
    }
    for hook in HOOKS:
        assert hook["types"] == ["yaml"] and "files" not in hook  # not only under designs/
        assert "--designs-only" in hook["entry"]


def test_a_broken_design_anywhere_fails_and_other_yaml_is_skipped(tmp_path):
    deep = tmp_path / "hardware" / "grippers"
    deep.mkdir(parents=True)
    broken = deep / "gripper.yaml"
    broken.write_text((ROOT / "tests" / "broken" / "bare-number.yaml").read_text())
    workflow = tmp_path / "ci.yml"
    workflow.write_text("on: push\njobs: {test: {runs-on: ubuntu-latest}}\n")
    modeline = tmp_path / "draft.yaml"  # no format line, but the tubenet modeline: checked
    modeline.write_text("# yaml-language-server: $schema=../tubenet-design.schema.json\nname: x\n")
    for hook in HOOKS:
        result = run_hook(hook, [broken, workflow, modeline])
        assert result.exit_code == 1
        assert f"{broken}:11:" in result.stdout and f"{modeline}:" in result.stdout
        assert f"{workflow}: skipped, not a tubenet design" in result.stderr
        assert str(workflow) not in result.stdout
        assert run_hook(hook, [workflow]).exit_code == 0
    good = ROOT / "designs" / "helix.yaml"
    assert run_hook(HOOKS[0], [good, workflow]).exit_code == 0


def test_the_targets_hook_fails_a_missed_target(tmp_path):
    (hook,) = [h for h in HOOKS if h["id"] == "tubenet-targets"]
    solved = ROOT / "designs" / "lifter.yaml"
    missed = tmp_path / "lifter.yaml"
    missed.write_text(solved.read_text().replace("shrink_ratio: 0.7", "shrink_ratio: 0.4"))
    assert run_hook(hook, [solved]).exit_code == 0
    result = run_hook(hook, [missed])
    assert result.exit_code == 1 and "targets[0]: shrink_ratio at 60 kPa missed" in result.stdout


def test_documented_rev_is_not_an_invented_tag():
    text = (ROOT / "docs" / "development.md").read_text() + (
        ROOT / ".pre-commit-hooks.yaml"
    ).read_text()
    revs = re.findall(r"rev:\s*(\S+)", text)
    assert revs and all(r.startswith("<") for r in revs), revs  # a placeholder: pin your commit
    assert "v0.1.0" not in text
