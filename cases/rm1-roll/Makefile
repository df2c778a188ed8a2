# The pipeline of this case (one mesh: nothing moves relative to the body): make -C cases/NAME [-jN] (see README.md here, and
# ../pipeline.mk for the targets, the variables and how -jN and the threads share the cores).
# Products go to out/: steps.mk and plan.txt (the step plan), meshes/, operators/, logs/,
# summary.txt.
CASE := case.toml
OUT  := out
include ../pipeline.mk
