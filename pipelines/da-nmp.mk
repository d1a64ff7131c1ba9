# da-nmp: Dynamic Allowance, non-manual power and the RS assessment (3.6, 3.7,
# 5.1.2), polar.pb to rated.pb.
DA_NMP ?= $(BIN)/da-nmp
STAGE_FILES += rated.pb

$(OUT)/%/rated.pb: $(OUT)/%/polar.pb $(OUT)/%/lpp.pb $(OUT)/%/rig.pb $(FLEET)/%/boat.txtpb $(DA_NMP) $(RULES)
	@mkdir -p $(@D)
	@$(STAGE) $@ $(RUN) $(DA_NMP) $(OUT)/$*/polar.pb $(OUT)/$*/lpp.pb $(OUT)/$*/rig.pb $(FLEET)/$*/boat.txtpb --rules $(RULES) -o $@
