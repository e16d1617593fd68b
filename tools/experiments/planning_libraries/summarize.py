"""The planning_libraries tables from the committed score.csv files (what the README quotes).

    python tools/experiments/planning_libraries/summarize.py

One table per robot: a row per suite scenario, a column per library (executed time to goal, s;
"missed" for a goal not reached), then goals reached, the mean executed time to goal with a
missed goal at its penalty (the score), the mean over the goals every column reached, and the
planning wall time and propagations summed over the suite.
"""

from __future__ import annotations

import csv
from pathlib import Path

HERE = Path(__file__).parent
ROBOTS = {
    "snake7": ["snake7_boknn", "snake7_gp-elites", "snake7_mc", "snake7_2d_gp-elites"],
    "superball": [
        "superball_boknn",
        "superball_gp-elites",
        "superball_map-elites",
        "superball_2d_gp-elites",
        "superball_2d_gp-elites_1250",
        "superball_2d_gp-elites_1250_s1",
        "superball_2d_gp-elites_1250_s2",
    ],
    "ant": ["ant_boknn", "ant_2d_gp-elites"],
}


def read(name: str) -> list[dict] | None:
    path = HERE / name / "score.csv"
    return list(csv.DictReader(path.open())) if path.is_file() else None


def table(robot: str) -> str:
    columns = []
    for base in ROBOTS[robot]:
        for name in (base, f"{base}_short"):
            rows = read(name)
            if rows is not None:
                columns.append((name, {r["scenario"]: r for r in rows}))
    if not columns:
        return f"{robot}: no score.csv yet\n"
    scenarios = list(columns[0][1])
    common = [s for s in scenarios if all(c[s]["reached"] == c[s]["draws"] for _, c in columns)]
    lines = [
        "| scenario | " + " | ".join(name for name, _ in columns) + " |",
        "|---|" + "---|" * len(columns),
    ]
    for s in scenarios:
        cells = []
        for _, c in columns:
            r = c[s]
            cells.append(
                "missed" if r["time_to_goal_s"] == "" else f"{float(r['time_to_goal_s']):.2f}"
            )
        lines.append(f"| {s} | " + " | ".join(cells) + " |")

    def row(label: str, value) -> str:
        return f"| {label} | " + " | ".join(value(c) for _, c in columns) + " |"

    lines.append(
        row("goals reached", lambda c: f"{sum(int(r['reached']) for r in c.values())}/{len(c)}")
    )
    lines.append(
        row("score (s)", lambda c: f"{sum(float(r['score_s']) for r in c.values()) / len(c):.2f}")
    )
    lines.append(
        row(
            f"mean over the {len(common)} goals all reach (s)",
            lambda c: (
                f"{sum(float(c[s]['time_to_goal_s']) for s in common) / max(1, len(common)):.2f}"
            ),
        )
    )
    lines.append(
        row(
            "planning wall (s)", lambda c: f"{sum(float(r['wall_time_s']) for r in c.values()):.0f}"
        )
    )
    lines.append(
        row(
            "propagations",
            lambda c: f"{sum(int(r['physics_propagations']) for r in c.values()):,}",
        )
    )
    return "\n".join(lines) + "\n"


def main() -> None:
    for robot in ROBOTS:
        print(f"### {robot}\n")
        print(table(robot))


if __name__ == "__main__":
    main()
