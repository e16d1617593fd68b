"""superball's design numbers and documented gaits; the robot itself is `superball.yaml`.

The thesis' 6-bar spherical tensegrity (§3.2) with its 5-parameter CPG.

The MJCF (superball.xml) is generated from the design numbers below by
gaitplan/robots/superball_mjcf.py, which also documents the geometry and the cable pattern.

Thresholds (thesis §4.3). Stable: after the settle, the direction of travel turns at a rate that
no 4 s window (nor any of the 3 starts) departs from by more than 5 °/s, and every start's CoM
speed is at least 0.1 m/s. The thesis' speed threshold is 1.0 in NTRT's units, which are
decimetres: 0.1 m/s. NTRT's SUPERball (1.5 m rods) is the size of ours (1.6 m), so the same
threshold means the same thing: about one rod length every 16 s, a robot that really travels
rather than rocking in place on its face (zero amplitudes measure ~0.00 m/s, slow rocking gaits
0.02–0.08 m/s). A ball cannot tip over, so `min_up_z` is −1 (never "tipped").
"""

from __future__ import annotations

import math

ROD_LENGTH_M = 1.6
ROD_MASS_KG = 3.5
ROD_RADIUS_M = 0.025
ROD_AXIAL_RADIUS_M = 0.075
CABLE_STIFFNESS_N_M = 2000.0
CABLE_DAMPING_N_S_M = 30.0
CABLE_REST_LENGTH_M = 0.9
CABLE_MAX_TENSION_N = 1500.0
MIN_REST_LENGTH_M = 0.4
# Integration (tools/experiments/superball_timestep, variants.txt: medians over 4 seeds). Crawling
# gaits slide and twist the rods over the floor, and MuJoCo's first-order integrators converge
# slowly on them (cause not pinned down): "crawl-fast" turned 16.4 / 21.6 / 27.5 / 31.0 deg/s
# at 5 / 2.5 / 1.25 / 0.625 ms with implicitfast and 45.4 / 41.0 / 37.1 / 35.2 deg/s with
# Euler, both creeping towards ~34. RK4 gives 34.9 / 33.6 / 33.9 / 34.1 deg/s at 10 / 5 / 2.5 /
# 1.25 ms, and RK4 at 10 ms costs what implicitfast did at 5 ms (0.17 s per 3-start gait).
# superball_mjcf.py writes these (and the cable numbers) into superball.xml, which a test keeps
# equal to its output: the compiled model's step is the one that runs, read from there by the
# robot file's checks and the CPG; nothing else holds a copy.
INTEGRATOR = "RK4"
TIMESTEP_S = 0.01

# Documented gaits (nu, dphi, A_L, A_C, A_R); used by the tests and tools/experiments/superball_timestep/timestep_study.py.
# Figures: medians over seeds 0-3 at the model's RK4 10 ms (tools/experiments/superball_timestep).
# - "roll": the spec default, one travelling contraction wave round the ring. It shuffles and
#   rocks over the ring cable on the ground at ~0.30 m/s, curving a few deg/s to a side that
#   depends on the start, so robust scoring calls it unstable.
# - "crawl": ring nearly still, the left triangle (and a little of the right) pumping at 3·nu:
#   the body vibrates forward at ~0.22 m/s while curving left at ~13 deg/s, the same from every
#   start, beyond the last bin. Found by the 20,000-sample study at the earlier implicitfast
#   10 ms model (sample 1385 of seed 0, rounded).
# - "crawl-fast": the same mechanism, faster (~0.40 m/s) and turning ~35 deg/s, wobbling by more
#   than the steadiness limit: unstable (sample 905 of that study). At the earlier implicitfast
#   steps its turn rate was 16-30 deg/s and "stable", a numerical artefact.
# - "crawl-straight": the same mechanism nearly straight, in bin 5 ([0.5, 1.5) deg/s) at
#   ~0.25 m/s from every start (sample 1282 of seed 0 in the RK4 study, rounded).
DOCUMENTED_GAITS = {
    "roll": (0.5, math.pi / 3, 0.0, 0.25, 0.0),  # superball.yaml's defaults
    "crawl": (0.782, 2.429, 0.113, 0.012, 0.009),
    "crawl-fast": (0.716, -0.912, 0.198, 0.002, 0.041),
    "crawl-straight": (0.672, 2.562, 0.12, 0.025, 0.004),
}
