# off2hull: the measured offsets to hull.pb.
OFF2HULL ?= $(BIN)/off2hull
STAGE_FILES += hull.pb

$(call outputs,hull.pb): $(OUT)/%/hull.pb: $(FLEET)/%/boat.off $(OFF2HULL) $(call stamp,off2hull,$(OFF2HULL))
	@$(STAGE) $@ $(RUN) $(OFF2HULL) $< -o $@
