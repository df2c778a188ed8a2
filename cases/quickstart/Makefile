# The quickstart pipeline: make -C cases/quickstart [-jN]
# Today: build the RM-1 surface from its recipe, check it, write it for the mesher (.tri) and
# for ParaView (.vtp). The mesh, solve and post-processing targets join as the stages land.
# Every product is written atomically, so an interrupted make never leaves a file that
# looks up to date.

BIN    ?= ../../build/bin
MESHER := $(BIN)/mesher
OUT    := out

.PHONY: all clean
all: $(OUT)/rm1.tri $(OUT)/rm1.vtp

$(OUT)/rm1.tri $(OUT)/rm1.vtp &: case.toml $(MESHER)
	$(MESHER) geometry case.toml -o $(OUT)/rm1.tri --vtp $(OUT)/rm1.vtp

$(MESHER):
	@echo "$(MESHER) is missing: build first (./setup.sh or cmake --build build)" >&2; exit 1

clean:
	rm -rf $(OUT)
