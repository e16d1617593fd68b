"""A file of an installed package (a robot file's ``mjcf: {package: P, resource: R}``), located
without importing the package: a robot file must not make gaitplan run a module's code.

`P` must be a package (or a subpackage, ``gaitplan.robots``) of an installed distribution
(`importlib.metadata`); its folder is found by the import system's finders, which read no module,
and `R` is a path inside that folder (no ``..``, not absolute).
"""

from __future__ import annotations

import importlib.machinery
import importlib.metadata
import os
import sys
from pathlib import Path, PurePosixPath

from gaitplan.errors import InputError

__all__ = ["package_file"]


def _top_level_folders(top: str) -> list[Path]:
    """The folders of top-level package `top` on the import path, found without importing it."""
    module = sys.modules.get(top)
    if module is not None:  # already imported: its own folders
        return [Path(p) for p in getattr(module, "__path__", [])]
    for finder in sys.meta_path:
        find = getattr(finder, "find_spec", None)
        if find is None:
            continue
        try:
            spec = find(top, None)
        except (ImportError, ValueError, TypeError):
            continue
        if spec is not None:
            return [Path(p) for p in (spec.submodule_search_locations or [])]
    spec = importlib.machinery.PathFinder.find_spec(top)
    return [] if spec is None else [Path(p) for p in (spec.submodule_search_locations or [])]


def package_file(package: str, resource: str, where: str) -> Path:
    """The absolute path of file `resource` of installed package `package`; InputError naming
    the robot file (`where`) and the key otherwise."""
    parts = package.split(".")
    if any(not p.isidentifier() for p in parts):
        raise InputError(f"{where}: mjcf.package {package!r} is not a Python package name")
    distributions = importlib.metadata.packages_distributions().get(parts[0])
    if not distributions:
        extra = " (or pip install 'gaitplan[ant]')" if parts[0] == "gymnasium" else ""
        raise InputError(
            f"{where}: mjcf.package {package!r} is not importable by this Python "
            f"({sys.executable}): no installed distribution has a package {parts[0]!r}; install "
            f"the package that provides it, e.g. pip install {parts[0].replace('_', '-')}{extra}"
        )
    relative = PurePosixPath(resource)
    if relative.is_absolute() or ".." in relative.parts or "\\" in resource:
        raise InputError(
            f"{where}: mjcf.resource {resource!r} must be a relative path inside the package"
        )
    for folder in _top_level_folders(parts[0]):
        root = folder.joinpath(*parts[1:])
        if not (root / "__init__.py").is_file() and len(parts) > 1:
            continue
        file = root.joinpath(*relative.parts)
        if file.is_file() and Path(os.path.realpath(file)).is_relative_to(os.path.realpath(root)):
            return Path(os.path.abspath(file))
    raise InputError(
        f"{where}: mjcf.resource {resource!r} is not a file of package {package} "
        f"(of distribution {distributions[0]})"
    )
