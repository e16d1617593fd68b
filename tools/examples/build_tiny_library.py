"""Build a tiny snake7 library with BOkNN (12 evaluations on 2 workers) into a temporary folder,
with a progress callback, then resume it to 16 evaluations: the resumed run keeps its 12. The
gait-switch table is simulated once, for the library of 16 (`switches=False` on the first build).

    python tools/examples/build_tiny_library.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import gaitplan


def main() -> gaitplan.BuildReport:
    with tempfile.TemporaryDirectory() as tmp:
        run_dir = Path(tmp) / "run"
        seen = []
        first = gaitplan.build_library(
            "snake7", "boknn", 12, run_dir=run_dir, workers=2,
            progress=lambda done, budget, rate, best: seen.append(done), switches=False,
        )  # fmt: skip
        print(f"{len(first.library.gaits)} bins after {max(seen)}/12 evaluations")
        second = gaitplan.build_library(resume=run_dir, budget=16)
        assert second.library.provenance.evaluations_used == 16
        assert first.library.switch is None and second.library.switch is not None
        print(f"resumed: {second.n_replayed} replayed, {len(second.library.gaits)} bins at 16")
        return second


if __name__ == "__main__":
    main()
