"""The scaling table (markdown) from results.json: python tools/experiments/ray_scaling/table.py"""

from __future__ import annotations

import json
from pathlib import Path

r = json.loads((Path(__file__).parent / "results.json").read_text())
print(f"per-task overhead (no-op call, 1 worker): {1000 * r['overhead_s']:.1f} ms")
print(f"load average before / after: {r['loadavg_before'][0]:.1f} / {r['loadavg_after'][0]:.1f}")
print()
print(
    "| robot | tasks/s, 1 worker | tasks/s, 2 workers | efficiency | 10×5 on 8 / 64 / 512 cores, h |"
)
print("|---|---|---|---|---|")
for robot, m in r["robots"].items():
    p = m["projection_10x5_h"]
    print(
        f"| {robot} | {m['tasks_per_s_1']:.2f} | {m['tasks_per_s_2']:.2f} | {m['efficiency_2']:.2f} "
        f"| {p['8']:.1f} / {p['64']:.2f} / {p['512']:.2f} |"
    )
