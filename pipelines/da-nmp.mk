# da-nmp: Dynamic Allowance, non-manual power and the RS assessment (3.6, 3.7,
# 5.1.2), polar.pb to rated.pb.
DA_NMP ?= $(BIN)/da-nmp
STAGE_FILES += rated.pb

$(call outputs,rated.pb): $(OUT)/%/rated.pb: $(OUT)/%/polar.pb $(OUT)/%/lpp.pb $(OUT)/%/rig.pb \
                                             $(FLEET)/%/boat.txtpb $(DA_NMP) $(call rules_read,da-nmp) \
                                             $(call stamp,da-nmp,$(DA_NMP) --rules $(RULES))
	@$(STAGE) $@ $(RUN) $(DA_NMP) $(OUT)/$*/polar.pb $(OUT)/$*/lpp.pb $(OUT)/$*/rig.pb $(FLEET)/$*/boat.txtpb --rules $(RULES_PB) -o $@
$(call rules_read,da-nmp): $(RULES_PB) $(DA_NMP)
	@$(call write_rules_read,$(DA_NMP))
