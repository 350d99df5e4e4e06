import os
import stat
from pathlib import Path

import pytest

from tubenet_cli.io import write_atomic


def test_write_atomic_replaces_whole_file_with_plain_permissions(tmp_path):
    target = tmp_path / "out.gcode"
    target.write_text("old")
    write_atomic(target, "new content\n")
    assert target.read_text() == "new content\n"
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~umask
    assert [p.name for p in tmp_path.iterdir()] == ["out.gcode"]


def test_failed_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "out.svg"
    target.write_text("old")

    with pytest.raises(TypeError):
        write_atomic(target, 12345)  # type: ignore[arg-type]
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["out.svg"]


def test_missing_folder_names_the_target(tmp_path):
    with pytest.raises(OSError) as info:
        write_atomic(tmp_path / "no" / "x.svg", "x")
    assert info.value.filename == str(tmp_path / "no" / "x.svg")


def test_a_special_file_is_written_in_place_not_replaced(tmp_path):
    """`-o /dev/null` as root must not rename a regular file over the device: a FIFO stands in."""
    import threading

    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_text()))
    reader.start()
    write_atomic(fifo, "through the pipe\n")
    reader.join(timeout=10)
    assert received == ["through the pipe\n"]
    assert stat.S_ISFIFO(fifo.stat().st_mode)  # still the FIFO, not a regular file
    assert [p.name for p in tmp_path.iterdir()] == ["pipe"]  # no temporary left


def test_write_all_writes_every_file_or_none(tmp_path):
    from tubenet_cli.io import write_all

    first, second = tmp_path / "a.txt", tmp_path / "missing" / "b.txt"
    first.write_text("old\n")
    with pytest.raises(OSError) as error:
        write_all([(first, "new\n"), (second, "b\n")])
    assert error.value.filename == str(second)  # named by its target, not the temporary
    assert first.read_text() == "old\n"  # the first target untouched: none was renamed
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt"]  # no temporary left
    write_all([(first, "new\n"), (tmp_path / "c.txt", (c for c in ["x" * 70_000, "y\n"]))])
    assert first.read_text() == "new\n"
    assert (tmp_path / "c.txt").read_text() == "x" * 70_000 + "y\n"  # chunks, in order


def test_all_or_nothing_holds_outputs_until_the_command_succeeds(tmp_path):
    from tubenet_cli.io import all_or_nothing

    target = tmp_path / "out.txt"
    with pytest.raises(RuntimeError), all_or_nothing():
        write_atomic(target, "half\n")
        assert not target.exists()  # held, not written
        raise RuntimeError("the command fails after its first output")
    assert not target.exists()
    with all_or_nothing():
        write_atomic(target, "whole\n")
    assert target.read_text() == "whole\n"


def test_predict_json_streamed_is_json_dumps(tmp_path):
    import json

    from click.testing import CliRunner

    from tubenet_cli.cli import main

    design = Path(__file__).resolve().parent.parent / "designs" / "finger.yaml"
    out = CliRunner().invoke(main, ["predict", str(design), "--json"]).stdout
    assert out == json.dumps(json.loads(out), indent=2, ensure_ascii=False) + "\n"


def test_streamed_stdout_goes_through_a_spool_that_spills_to_disk(monkeypatch, capsys):
    import tubenet_cli.io as io_module

    monkeypatch.setattr(io_module, "SPOOL", 16)  # past 16 bytes: a temporary file
    io_module.write_stdout(iter(["x" * 40, "é\n", "y" * 70000]))
    assert capsys.readouterr().out == "x" * 40 + "é\n" + "y" * 70000


def test_a_stream_that_fails_prints_nothing(capsys):
    import tubenet_cli.io as io_module

    def chunks():
        yield "{\n"
        raise ValueError("half-way")

    with pytest.raises(ValueError):
        io_module.write_stdout(chunks())
    assert capsys.readouterr().out == ""


def _spool(text):
    import tempfile

    spool = tempfile.SpooledTemporaryFile(max_size=16, mode="w+", encoding="utf-8", newline="")
    spool.write(text)
    spool.seek(0)
    return spool


def test_made_text_goes_to_stdout_as_it_is_and_its_files_are_closed(capsys):
    import tubenet_cli.io as io_module

    spool = _spool("é" * 30 + "\n" * 3 + "z" * (3 << 20))  # past 16 bytes: a file
    made = io_module.Made(["{head ", spool, " tail}\n"])
    assert io_module._spooled(made) is made  # complete already: no spool of its own
    io_module.write_stdout(made)
    assert capsys.readouterr().out == "{head " + "é" * 30 + "\n" * 3 + "z" * (3 << 20) + " tail}\n"
    assert spool.closed


def test_made_text_written_to_a_file(tmp_path):
    import tubenet_cli.io as io_module

    spool = _spool("rows\n" * 1000)
    write_atomic(tmp_path / "out.json", io_module.Made(["[", spool, "]"]))
    assert (tmp_path / "out.json").read_text() == "[" + "rows\n" * 1000 + "]"
    assert spool.closed
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]
