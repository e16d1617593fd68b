"""Write the README's "Python API" reference from the public docstrings (`gaitplan.__all__`).

    python tools/api_reference.py          # rewrite the section between the markers in README.md
    python tools/api_reference.py --check  # exit 1 if the README's section is out of date

The README is where a user looks first; `help(gaitplan.NAME)` shows each docstring whole.
"""

from __future__ import annotations

import argparse
import inspect
import sys
from pathlib import Path

import gaitplan

README = Path(__file__).resolve().parents[1] / "README.md"
START, END = "<!-- api:start -->", "<!-- api:end -->"


def reference() -> str:
    """One entry per public function (signature + first docstring paragraph), then the types."""
    functions, types = [], []
    for name in sorted(gaitplan.__all__):
        value = getattr(gaitplan, name)
        if name.startswith("__") or (isinstance(value, type) and issubclass(value, Exception)):
            continue
        doc = inspect.getdoc(value) or ""
        summary = " ".join(doc.split("\n\n")[0].split())
        if inspect.isfunction(value):
            signature = str(inspect.signature(value)).replace("'", "")
            functions.append(f"- `gaitplan.{name}{signature}` — {summary}")
        elif isinstance(value, type):
            types.append(f"- `gaitplan.{name}` — {summary}")
    return "\n".join(["Functions:", "", *functions, "", "Types:", "", *types])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    text = README.read_text()
    head, rest = text.split(START, 1)
    _, tail = rest.split(END, 1)
    new = f"{head}{START}\n{reference()}\n{END}{tail}"
    if args.check:
        if new != text:
            print(f"{README}: the Python API section is out of date; run {sys.argv[0]}")
            return 1
        return 0
    README.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main())
