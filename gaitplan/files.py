"""Files at the door: bounded readers for every YAML/JSON input, one atomic writer for every output.

Readers refuse what is not a regular file, what is larger than `MAX_INPUT_BYTES`, what is not
UTF-8, YAML aliases (alias bombs), duplicate YAML keys and nesting deeper than `MAX_NESTING`, each
with one line that names the file. Every file gaitplan writes goes through the writers here
(`write_atomic`, `write_via`, `open_append`, `open_lock`): none follows a symbolic link, none
replaces an input of the same command, a FIFO, device or directory, and each leaves the usual
permissions (0666 minus the umask). Within `command_inputs()` (a CLI command) every file read
through `read_bytes` or named to `note_input` is an input no output may replace.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import functools
import json
import os
import stat
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import IO

import yaml

from gaitplan.errors import InputError

__all__ = [
    "MAX_INPUT_BYTES",
    "MAX_NESTING",
    "MAX_YAML_BYTES",
    "check_output_path",
    "command_inputs",
    "load_json",
    "note_input",
    "open_append",
    "open_lock",
    "refuse_link",
    "load_yaml",
    "read_bytes",
    "read_text",
    "short",
    "write_atomic",
    "write_json_atomic",
    "write_via",
]

MAX_INPUT_BYTES = 64 * 1024 * 1024  # a library of 1,000 gaits is about 1 MB
MAX_NESTING = 32  # scenarios and libraries nest 4 levels deep
MAX_YAML_BYTES = 256 * 1024  # robot, world, scenario files: a few kB; PyYAML parses ~70 kB/s


def short(value: object, limit: int = 40) -> str:
    """`repr(value)` cut to `limit` characters, for error messages that quote user input."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _describe_os_error(path: str, exc: OSError) -> str:
    if not path.isprintable():  # a line break in a path must not break the one-line message
        path = short(path, 200)
    if exc.errno == errno.ENOENT:
        return f"{path}: no such file"
    if exc.errno == errno.ELOOP:
        return f"{path}: too many levels of symbolic links"
    if exc.errno in (errno.EACCES, errno.EPERM):
        return f"{path}: permission denied"
    if exc.errno == errno.ENOTDIR:
        return f"{path}: a parent of this path is not a directory"
    if exc.errno == errno.ENAMETOOLONG:
        return f"{short(path)}: file name too long"
    return f"{path}: {exc.strerror or exc}"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _check_path_text(path: str | Path, error: type[Exception]) -> str:
    if not isinstance(path, str | os.PathLike) or isinstance(path, bytes):
        raise error(f"expected a file path (a str or pathlib.Path), got {type(path).__name__}")
    text = os.fspath(path)
    if not isinstance(text, str):
        raise error(f"expected a file path (a str or pathlib.Path), got {type(text).__name__}")
    if text == "":
        raise error("an empty path was given where a file was expected")
    if "\0" in text:
        raise error(f"{short(text)}: a path may not contain a NUL character")
    return text


# ---------------------------------------------------------------- the running command's inputs

_inputs: set[tuple[int, int]] | None = None  # (device, inode) of every input, inside a command


@contextlib.contextmanager
def command_inputs() -> Iterator[None]:
    """Inside this block (one CLI command) every file read is an input no output may replace."""
    global _inputs
    outer = _inputs
    _inputs = set() if outer is None else outer
    try:
        yield
    finally:
        _inputs = outer


def note_input(path: str | Path | os.stat_result) -> None:
    """Record a file (or its `os.stat` result) as an input of the running command."""
    if _inputs is None:
        return
    try:
        info = path if isinstance(path, os.stat_result) else os.stat(path)
    except (OSError, ValueError):
        return
    _inputs.add((info.st_dev, info.st_ino))


def _is_input(info: os.stat_result) -> bool:
    return _inputs is not None and (info.st_dev, info.st_ino) in _inputs


def read_bytes(
    path: str | Path,
    *,
    error: type[Exception] = InputError,
    max_bytes: int = MAX_INPUT_BYTES,
    is_input: bool = True,
) -> bytes:
    """The first `max_bytes` + 1 bytes of a regular file, or `error` with one line.

    The file is an input of the running command (`note_input`) unless `is_input` is False: a
    file the command itself writes and reads back (a study's CSV it appends to)."""
    text_path = _check_path_text(path, error)
    try:
        fd = os.open(text_path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise error(_describe_os_error(text_path, exc)) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise error(f"{text_path}: expected a regular file, got {_kind(info.st_mode)}")
        if is_input:
            note_input(info)
        with os.fdopen(fd, "rb", closefd=False) as f:
            return f.read(max_bytes + 1)
    except OSError as exc:
        raise error(_describe_os_error(text_path, exc)) from None
    finally:
        os.close(fd)


def read_text(
    path: str | Path,
    *,
    error: type[Exception] = InputError,
    max_bytes: int = MAX_INPUT_BYTES,
    is_input: bool = True,
) -> str:
    """The UTF-8 text of a regular file of at most `max_bytes`, or `error` with one line."""
    raw = read_bytes(path, error=error, max_bytes=max_bytes, is_input=is_input)
    if len(raw) > max_bytes:
        raise error(f"{os.fspath(path)}: over the limit of {max_bytes} bytes")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise error(
            f"{os.fspath(path)}: not UTF-8 text (invalid byte at offset {exc.start})"
        ) from None


# ---------------------------------------------------------------- YAML


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader without aliases, duplicate keys or deep nesting."""

    depth = 0

    def compose_node(self, parent, index):  # noqa: ANN001 - PyYAML's signature
        if self.check_event(yaml.AliasEvent):
            mark = self.peek_event().start_mark
            raise yaml.YAMLError(f"line {mark.line + 1}: YAML aliases (*name) are not accepted")
        self.depth += 1
        if self.depth > MAX_NESTING:
            mark = self.peek_event().start_mark
            raise yaml.YAMLError(f"line {mark.line + 1}: nested deeper than {MAX_NESTING} levels")
        try:
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1

    def construct_mapping(self, node, deep=False):  # noqa: ANN001 - PyYAML's signature
        seen: set = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                duplicate = key in seen
            except TypeError:
                raise yaml.YAMLError(
                    f"line {key_node.start_mark.line + 1}: a mapping key must be a plain value"
                ) from None
            if duplicate:
                raise yaml.YAMLError(
                    f"line {key_node.start_mark.line + 1}: duplicate key {short(key)}"
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def load_yaml(path: str | Path, *, error: type[Exception] = InputError) -> object:
    """Parse a YAML file (at most `MAX_YAML_BYTES`) through the bounded reader and the strict
    loader."""
    text = read_text(path, error=error, max_bytes=MAX_YAML_BYTES)
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        first = str(exc).strip().splitlines()
        raise error(f"{os.fspath(path)}: not valid YAML: {' '.join(first[:1])}") from None
    except (ValueError, OverflowError):  # PyYAML's int() of more than 4,300 digits
        raise error(
            f"{os.fspath(path)}: not valid YAML: a number of more than 4300 digits"
        ) from None


# ---------------------------------------------------------------- JSON


def _refuse_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number JSON allows")


def _depth(value: object) -> int:
    """Nesting depth of parsed JSON, iteratively (a deep value must not recurse)."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, dict | list):
            deepest = max(deepest, level)
            children = item.values() if isinstance(item, dict) else item
            stack.extend((child, level + 1) for child in children)
    return deepest


def load_json(path: str | Path, *, error: type[Exception] = InputError) -> object:
    """Parse a JSON file through the bounded reader; NaN/Infinity and deep nesting refused."""
    text = read_text(path, error=error)
    try:
        value = json.loads(text, parse_constant=_refuse_constant)
    except RecursionError:
        raise error(f"{os.fspath(path)}: nested deeper than {MAX_NESTING} levels") from None
    except ValueError as exc:
        raise error(f"{os.fspath(path)}: not valid JSON: {exc}") from None
    if _depth(value) > MAX_NESTING:
        raise error(f"{os.fspath(path)}: nested deeper than {MAX_NESTING} levels")
    return value


# ---------------------------------------------------------------- writing


def check_output_path(
    path: str | Path,
    *,
    inputs: Iterable[str | Path] = (),
    flag: str = "output",
    error: type[Exception] = InputError,
) -> Path:
    """Refuse an output that would replace an input, a special file or a directory; return it.

    Call before any work starts, so a bad `--out` costs nothing: `inputs` are the command's
    input files and its other outputs (the same file twice is refused even before it exists),
    besides every input the running command has read (`command_inputs`); the nearest existing
    folder must accept a new file (probed with a temporary one).
    """
    if issubclass(error, InputError) and not flag.startswith("-"):
        error = functools.partial(InputError, parameter=flag)  # the CLI shows it as its flag
    text = _check_path_text(path, error)
    target = Path(text)
    try:
        info = os.stat(target)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise error(f"{flag} {_describe_os_error(text, exc)}") from None
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise error(f"{flag} {text}: expected a regular file to write, got {_kind(info.st_mode)}")
    if info is not None and _is_input(info):
        raise error(f"{flag} {text}: is an input of this command (gaitplan never replaces one)")
    for source in inputs:
        try:
            same = os.path.samefile(target, source)
        except (OSError, ValueError):
            same = os.path.realpath(target) == os.path.realpath(source)
        if same:
            raise error(f"{flag} {text}: is an input or another output of this command")
    parent = target.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise error(f"{flag} {text}: {parent} is not a directory")
    try:
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as exc:
        raise error(f"{flag} {text}: cannot create files in {parent} ({exc.strerror})") from None
    return target


def _new_file_mode(target: Path) -> int:
    """The mode of the regular file at `target` (not of a link's target), or 0666 - umask."""
    try:
        info = os.lstat(target)
        if stat.S_ISREG(info.st_mode):
            return stat.S_IMODE(info.st_mode)
    except FileNotFoundError:
        pass
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def write_via(path: str | Path, produce: Callable[[Path], None]) -> Path:
    """`produce(tmp)` writes a new file at `tmp` beside `path`; it is fsynced and renamed over
    `path`, so readers see the old or the new file and a link at `path` is replaced, never
    followed. For tools that write files themselves (matplotlib, Rerun, OMPL's converter);
    `tmp` ends with `path`'s suffix. A FIFO, device, directory or input at `path` is refused."""
    target = check_output_path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(_describe_os_error(str(target.parent), exc)) from None
    mode = _new_file_mode(target)
    try:
        fd, tmp = tempfile.mkstemp(
            prefix=f".{target.name}.", suffix=f".tmp{target.suffix}", dir=target.parent
        )
    except OSError as exc:
        raise InputError(_describe_os_error(str(target), exc)) from None
    os.close(fd)
    try:
        produce(Path(tmp))
        fd = os.open(tmp, os.O_RDONLY | os.O_NOFOLLOW)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write to a temp file beside `path`, fsync, then rename it over `path`.

    Readers see the old or the new file, never a part. The new file has the mode of the file it
    replaces, or 0666 minus the umask. A FIFO, device, directory or input at `path` is refused;
    a symbolic link at `path` is replaced, its target left alone.
    """
    payload = data.encode() if isinstance(data, str) else data
    write_via(path, lambda tmp: tmp.write_bytes(payload))


def write_json_atomic(path: str | Path, payload: object) -> None:
    """`payload` as indented JSON (no NaN), written with `write_atomic`."""
    write_atomic(path, json.dumps(payload, indent=1, allow_nan=False) + "\n")


def _open_no_follow(path: Path, flags: int, what: str) -> int:
    """`os.open` that neither follows a link nor blocks on a FIFO; a regular file or InputError."""
    try:
        fd = os.open(path, flags | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC, 0o666)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise InputError(
                f"{path}: is a symbolic link; gaitplan does not write {what} through one"
            ) from None
        if exc.errno == errno.ENXIO:
            raise InputError(f"{path}: expected a regular file to write, got a FIFO") from None
        raise InputError(_describe_os_error(str(path), exc)) from None
    info = os.fstat(fd)
    if not stat.S_ISREG(info.st_mode):
        os.close(fd)
        raise InputError(f"{path}: expected a regular file to write, got {_kind(info.st_mode)}")
    fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
    return fd


def open_append(path: str | Path) -> IO[str]:
    """`path` opened to append text (created if missing), never through a link or a FIFO."""
    target = check_output_path(path)
    fd = _open_no_follow(target, os.O_WRONLY | os.O_APPEND | os.O_CREAT, "a file")
    return os.fdopen(fd, "a", newline="")


def open_lock(path: str | Path) -> int:
    """A lock file's descriptor: created with O_EXCL|O_NOFOLLOW, or an existing regular file
    (a stale lock) opened without following a link. The caller `flock`s it."""
    target = Path(path)
    try:
        fd = os.open(
            target, os.O_RDWR | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC, 0o644
        )
    except FileExistsError:
        return _open_no_follow(target, os.O_RDWR, "a lock")
    except OSError as exc:
        raise InputError(_describe_os_error(str(target), exc)) from None
    return fd


def refuse_link(path: str | Path) -> None:
    """InputError if `path` is a symbolic link or exists as anything but a regular file (for
    files a library opens itself, such as SQLite's database and its -wal and -shm)."""
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        return
    except OSError as exc:
        raise InputError(_describe_os_error(str(path), exc)) from None
    if stat.S_ISLNK(info.st_mode):
        raise InputError(f"{path}: is a symbolic link; gaitplan does not write through one")
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"{path}: expected a regular file, got {_kind(info.st_mode)}")
