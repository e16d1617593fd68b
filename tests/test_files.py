"""The input layer's readers and the one atomic writer: bounded, strict, never replacing an input."""

from __future__ import annotations

import os
import stat

import pytest

from gaitplan.errors import InputError
from gaitplan.files import (
    MAX_NESTING,
    check_output_path,
    load_json,
    load_yaml,
    read_text,
    write_atomic,
)


def _one_line(exc: pytest.ExceptionInfo) -> str:
    text = str(exc.value)
    assert "\n" not in text
    return text


def test_reader_refuses_directories_fifos_missing_and_non_utf8(tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    utf16 = tmp_path / "u16.yaml"
    utf16.write_bytes("name: x\n".encode("utf-16"))
    cases = {
        tmp_path: "a directory",
        fifo: "a FIFO",
        tmp_path / "nope.yaml": "no such file",
        utf16: "not UTF-8",
        "": "empty path",
    }
    for path, expected in cases.items():
        with pytest.raises(InputError) as exc:
            read_text(path)
        assert expected in _one_line(exc)


def test_reader_bounds_the_size(tmp_path):
    big = tmp_path / "big.json"
    big.write_text("[" + "0," * 100 + "0]")
    with pytest.raises(InputError, match="over the limit"):
        read_text(big, max_bytes=50)
    assert read_text(big, max_bytes=10_000).startswith("[0,")


def test_yaml_aliases_duplicates_and_depth_are_refused(tmp_path):
    cases = {
        "a: &x [1, 2]\nb: *x\n": "aliases",
        "a: 1\nb: 2\na: 3\n": "duplicate key 'a'",
        "a: " + "[" * (MAX_NESTING + 5) + "]" * (MAX_NESTING + 5) + "\n": "nested deeper",
    }
    for i, (text, expected) in enumerate(cases.items()):
        path = tmp_path / f"case{i}.yaml"
        path.write_text(text)
        with pytest.raises(InputError) as exc:
            load_yaml(path)
        message = _one_line(exc)
        assert expected in message and str(path) in message
    ok = tmp_path / "ok.yaml"
    ok.write_text("a: {b: [1, 2.5, x]}\n")
    assert load_yaml(ok) == {"a": {"b": [1, 2.5, "x"]}}


def test_json_depth_and_nan_are_refused(tmp_path):
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InputError, match="nested deeper"):
        load_json(deep)
    nan = tmp_path / "nan.json"
    nan.write_text('{"a": NaN}')
    with pytest.raises(InputError, match="NaN"):
        load_json(nan)


def test_atomic_write_keeps_usual_permissions_and_refuses_special_targets(tmp_path):
    target = tmp_path / "sub" / "out.json"
    write_atomic(target, "{}\n")
    umask = os.umask(0)
    os.umask(umask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~umask
    os.chmod(target, 0o640)
    write_atomic(target, "[]\n")
    assert target.read_text() == "[]\n" and stat.S_IMODE(target.stat().st_mode) == 0o640
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    for bad, expected in [(fifo, "a FIFO"), (tmp_path, "a directory")]:
        with pytest.raises(InputError, match=expected):
            write_atomic(bad, "x")
    assert stat.S_ISFIFO(fifo.stat().st_mode)
    assert [p.name for p in (tmp_path / "sub").iterdir()] == ["out.json"]  # no temp left behind


def test_an_output_aimed_at_an_input_is_refused(tmp_path):
    source = tmp_path / "scenario.yaml"
    source.write_text("name: x\n")
    link = tmp_path / "link.yaml"
    link.symlink_to(source)
    for target in (source, link):
        with pytest.raises(InputError, match="--out .* input or another output"):
            check_output_path(target, inputs=[source], flag="--out")
    assert source.read_text() == "name: x\n"
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(InputError, match="not a directory"):
        check_output_path(blocker / "out.json", flag="--out")


# ---------------------------------------------------------------- no write follows a link (issue 35)


def test_every_writer_replaces_or_refuses_a_link_and_leaves_its_target(tmp_path):
    from gaitplan.files import open_append, open_lock, refuse_link, write_via

    victim = tmp_path / "victim.txt"
    victim.write_text("precious\n")
    for name in ("atomic.json", "via.png"):
        (tmp_path / name).symlink_to(victim)
    write_atomic(tmp_path / "atomic.json", "{}\n")
    write_via(tmp_path / "via.png", lambda tmp: tmp.write_bytes(b"png"))
    for name, content in (("atomic.json", "{}\n"), ("via.png", "png")):
        assert not (tmp_path / name).is_symlink() and (tmp_path / name).read_text() == content
    for name, opener in (("append.csv", open_append), ("run.lock", open_lock)):
        (tmp_path / name).symlink_to(victim)
        with pytest.raises(InputError, match="symbolic link") as exc:
            opener(tmp_path / name)
        _one_line(exc)
    (tmp_path / "db.sqlite-wal").symlink_to(victim)
    with pytest.raises(InputError, match="symbolic link"):
        refuse_link(tmp_path / "db.sqlite-wal")
    assert victim.read_text() == "precious\n"


def test_a_lock_is_created_exclusively_or_reopened_when_stale(tmp_path):
    from gaitplan.files import open_lock

    fd = open_lock(tmp_path / "run.lock")
    os.write(fd, b"process 1\n")
    os.close(fd)
    again = open_lock(tmp_path / "run.lock")  # a stale lock of a killed build: reused
    assert os.read(again, 100) == b"process 1\n"
    os.close(again)
    os.mkfifo(tmp_path / "fifo.lock")
    with pytest.raises(InputError, match="FIFO"):
        open_lock(tmp_path / "fifo.lock")


def test_an_appended_fifo_is_refused_without_blocking(tmp_path):
    from gaitplan.files import open_append

    os.mkfifo(tmp_path / "samples.csv")
    with pytest.raises(InputError, match="FIFO"):
        open_append(tmp_path / "samples.csv")


def test_inside_a_command_no_output_replaces_a_file_it_read(tmp_path):
    from gaitplan.files import command_inputs
    from gaitplan.files import load_yaml as read

    world = tmp_path / "w.yaml"
    world.write_text("gravity: earth\n")
    write_atomic(tmp_path / "w.yaml", "gravity: moon\n")  # outside a command: allowed
    (tmp_path / "alias.yaml").symlink_to(world)
    os.link(world, tmp_path / "hardlink.yaml")
    with command_inputs():
        read(tmp_path / "alias.yaml")
        for name in ("w.yaml", "alias.yaml", "hardlink.yaml"):
            with pytest.raises(InputError, match="is an input") as exc:
                write_atomic(tmp_path / name, "gravity: 0\n")
            _one_line(exc)
    write_atomic(tmp_path / "w.yaml", "gravity: mars\n")  # the command is over
    assert world.read_text() == "gravity: mars\n"


def test_a_path_that_is_not_a_path_is_one_line(tmp_path):
    for value in (123, None, b"bytes", 1.5):
        with pytest.raises(InputError, match="expected a file path"):
            read_text(value)
