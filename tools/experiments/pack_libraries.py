"""Pack a comparison's per-run libraries into one file, and read them back.

    python -m tools.experiments.pack_libraries tools/experiments/compare_superball

`gaitplan compare` leaves one library per pair (`DIR/runs/<method>-t<k>/library.json`, not
committed: 60 files for one experiment). Where a README quotes the runs' final gaits, the
libraries are committed once, packed as `DIR/runs/libraries.json` = {pair name: library}.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from gaitplan.errors import InputError

PACKED = "libraries.json"


def pack_libraries(directory: Path) -> Path:
    """Write DIR/runs/libraries.json from DIR/runs/*/library.json; returns its path."""
    runs = Path(directory) / "runs"
    found = {p.parent.name: json.loads(p.read_text()) for p in sorted(runs.glob("*/library.json"))}
    if not found:
        raise InputError(f"{runs}: no */library.json to pack")
    path = runs / PACKED
    path.write_text(json.dumps(found, separators=(",", ":"), sort_keys=True) + "\n")
    return path


def read_libraries(directory: Path) -> dict[str, dict]:
    """{pair name: library dict} of a comparison: the packed file, else the per-run files."""
    runs = Path(directory) / "runs"
    packed = runs / PACKED
    if packed.exists():
        return json.loads(packed.read_text())
    found = {p.parent.name: json.loads(p.read_text()) for p in sorted(runs.glob("*/library.json"))}
    if not found:
        raise InputError(f"{runs}: no {PACKED} and no */library.json")
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=Path, help="a `gaitplan compare` output folder")
    print(pack_libraries(parser.parse_args().dir))


if __name__ == "__main__":
    main()
