# The quickstart pipeline: make -C cases/quickstart [-jN]
# Today: the RM-1 surface from its recipe, checked (.tri for other tools, .vtp for ParaView),
# and its cut-cell mesh (out/rm1.cwm, the cells as out/rm1.vtu, the wetted surface as
# out/rm1_surface.vtp). The solve and post-processing targets join as the stages land.
# Every product is written atomically, so an interrupted make never leaves a file that
# looks up to date.

BIN    ?= ../../build/bin
MESHER := $(BIN)/mesher
OUT    := out

.PHONY: all clean
all: $(OUT)/rm1.tri $(OUT)/rm1.vtp $(OUT)/rm1.cwm

$(OUT)/rm1.tri $(OUT)/rm1.vtp &: case.toml $(MESHER)
	$(MESHER) geometry case.toml -o $(OUT)/rm1.tri --vtp $(OUT)/rm1.vtp

$(OUT)/rm1.cwm $(OUT)/rm1.vtu $(OUT)/rm1_surface.vtp &: case.toml $(MESHER)
	$(MESHER) case.toml -o $(OUT)/rm1.cwm --vtk $(OUT)/rm1.vtu

$(MESHER):
	@echo "$(MESHER) is missing: build first (./setup.sh or cmake --build build)" >&2; exit 1

clean:
	rm -rf $(OUT)
