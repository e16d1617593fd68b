"""A robot's suite for another robot file of the same robot (its 2-D behaviour-space twin).

    python tools/experiments/planning_libraries/suite.py SUITE_DIR ROBOT_FILE OUT_DIR

writes OUT_DIR/suite.yaml and one scenario per suite scenario, identical but for `robot:` (the
robot file's absolute path) and without `library:` (`gaitplan library score LIB` plans with
LIB). The scenarios keep their names, so their rows line up with the original suite's.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("suite", type=Path)
    parser.add_argument("robot", type=Path)
    parser.add_argument("out", type=Path)
    args = parser.parse_args()
    listed = yaml.safe_load((args.suite / "suite.yaml").read_text())["scenarios"]
    args.out.mkdir(parents=True, exist_ok=True)
    names = []
    for entry in listed:
        source = (args.suite / entry).resolve()
        scenario = yaml.safe_load(source.read_text())
        scenario["robot"] = str(args.robot.resolve())
        scenario.pop("library", None)
        name = f"{source.parent.name}_{source.name}"
        (args.out / name).write_text(yaml.safe_dump(scenario, sort_keys=False))
        names.append(name)
    (args.out / "suite.yaml").write_text(yaml.safe_dump({"scenarios": names}))
    print(f"wrote {args.out}: {len(names)} scenarios for {args.robot}")


if __name__ == "__main__":
    main()
