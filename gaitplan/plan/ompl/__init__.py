"""OMPL control-space planners over a control set: RRT, KPIECE1, EST (C++) and SST (Python).

`space` maps the problem onto OMPL types, `goal` is the goal region, `sst` the Python planner,
`run` drives one run and `result` turns its tree into a `SearchTree`. The planner registry
(`gaitplan.plan.planners`) names the planners; these modules import OMPL, so they are imported
only when an OMPL planner runs.
"""
