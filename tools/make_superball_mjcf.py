"""Regenerate gaitplan/robots/superball.xml: python tools/make_superball_mjcf.py [--check].

The generator lives in the package (gaitplan/robots/superball_mjcf.py, which documents the
geometry); this is the same as `python -m gaitplan.robots.superball_mjcf`.
"""

from __future__ import annotations

from gaitplan.robots.superball_mjcf import main

if __name__ == "__main__":
    main()
