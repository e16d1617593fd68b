# The model itself: the executed world is the planner's.
name: none
