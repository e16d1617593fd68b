"""Load both shipped snake7 libraries as pandas DataFrames and compare their speed per bin
(needs the `frames` extra: pip install 'gaitplan[frames]').

    python tools/examples/library_table.py
"""

from __future__ import annotations

from pathlib import Path

import gaitplan

ROOT = Path(__file__).resolve().parents[2]


def main():
    frames = {
        method: gaitplan.library_frame(ROOT / "libraries" / f"snake7_{method}.json").set_index(
            "bin"
        )
        for method in ("boknn", "mc")
    }
    speeds = frames["boknn"][["forward_velocity_m_s"]].merge(
        frames["mc"][["forward_velocity_m_s"]],
        left_index=True,
        right_index=True,
        how="left",
        suffixes=("_boknn", "_mc"),
    )  # merge, not join: pandas 3 deprecates join's lsuffix/rsuffix
    print(speeds.round(3).to_string())
    print(f"BOkNN faster in {(speeds.iloc[:, 0] > speeds.iloc[:, 1]).sum()} of {len(speeds)} bins")
    return speeds


if __name__ == "__main__":
    main()
