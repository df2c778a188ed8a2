# The pipeline of this case (one mesh: the whole domain pitches): make -C cases/NAME [-jN]
# (see README.md here, and ../pipeline.mk for the targets and variables).
CASE := case.toml
OUT  := out
include ../pipeline.mk
