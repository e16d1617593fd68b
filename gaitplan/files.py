"""Files at the door: bounded readers for every YAML/JSON input, one atomic writer for every output.

Readers refuse what is not a regular file, what is larger than `MAX_INPUT_BYTES`, what is not
UTF-8, YAML aliases (alias bombs), duplicate YAML keys and nesting deeper than `MAX_NESTING`, each
with one line that names the file. The writer never replaces an input of the same command, never
replaces a FIFO, device or directory, and leaves the usual permissions (0666 minus the umask).
"""

from __future__ import annotations

import errno
import functools
import json
import os
import stat
import tempfile
from collections.abc import Iterable
from pathlib import Path

import yaml

from gaitplan.errors import InputError

__all__ = [
    "MAX_INPUT_BYTES",
    "MAX_NESTING",
    "check_output_path",
    "load_json",
    "load_yaml",
    "read_bytes",
    "read_text",
    "short",
    "write_atomic",
    "write_json_atomic",
]

MAX_INPUT_BYTES = 64 * 1024 * 1024  # a library of 1,000 gaits is about 1 MB
MAX_NESTING = 32  # scenarios and libraries nest 4 levels deep


def short(value: object, limit: int = 40) -> str:
    """`repr(value)` cut to `limit` characters, for error messages that quote user input."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _describe_os_error(path: str, exc: OSError) -> str:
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
    text = os.fspath(path)
    if text == "":
        raise error("an empty path was given where a file was expected")
    if "\0" in text:
        raise error(f"{short(text)}: a path may not contain a NUL character")
    return text


def read_bytes(
    path: str | Path,
    *,
    error: type[Exception] = InputError,
    max_bytes: int = MAX_INPUT_BYTES,
) -> bytes:
    """The first `max_bytes` + 1 bytes of a regular file, or `error` with one line."""
    text_path = _check_path_text(path, error)
    try:
        fd = os.open(text_path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise error(_describe_os_error(text_path, exc)) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            raise error(f"{text_path}: expected a regular file, got {_kind(info.st_mode)}")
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
) -> str:
    """The UTF-8 text of a regular file of at most `max_bytes`, or `error` with one line."""
    raw = read_bytes(path, error=error, max_bytes=max_bytes)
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
    """Parse a YAML file through the bounded reader and the strict loader."""
    text = read_text(path, error=error)
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        first = str(exc).strip().splitlines()
        raise error(f"{os.fspath(path)}: not valid YAML: {' '.join(first[:1])}") from None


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
    and the nearest existing folder must accept a new file (probed with a temporary one).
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
    for source in inputs:
        try:
            same = os.path.samefile(target, source)
        except OSError:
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


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write to a temp file beside `path`, fsync, then rename it over `path`.

    Readers see the old or the new file, never a part. The new file has the mode of the file it
    replaces, or 0666 minus the umask. A FIFO, device or directory at `path` is refused.
    """
    target = check_output_path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(_describe_os_error(str(target.parent), exc)) from None
    try:
        mode = stat.S_IMODE(os.stat(target).st_mode)
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    payload = data.encode() if isinstance(data, str) else data
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    except OSError as exc:
        raise InputError(_describe_os_error(str(target), exc)) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_json_atomic(path: str | Path, payload: object) -> None:
    """`payload` as indented JSON (no NaN), written with `write_atomic`."""
    write_atomic(path, json.dumps(payload, indent=1, allow_nan=False) + "\n")
