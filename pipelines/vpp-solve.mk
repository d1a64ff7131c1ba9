# vpp-solve: the velocity prediction (chapter 3), lpp.pb + rig.pb + boat.txtpb to polar.pb.
VPP_SOLVE ?= $(BIN)/vpp-solve
STAGE_FILES += polar.pb

$(call outputs,polar.pb): $(OUT)/%/polar.pb: $(OUT)/%/lpp.pb $(OUT)/%/rig.pb $(FLEET)/%/boat.txtpb \
                                             $(VPP_SOLVE) $(call rules_read,vpp-solve) $(call stamp,vpp-solve,$(VPP_SOLVE) --rules $(RULES))
	@$(STAGE) $@ $(RUN) $(VPP_SOLVE) $(OUT)/$*/lpp.pb $(OUT)/$*/rig.pb $(FLEET)/$*/boat.txtpb --rules $(RULES_PB) -o $@
$(call rules_read,vpp-solve): $(RULES_PB) $(VPP_SOLVE)
	@$(call write_rules_read,$(VPP_SOLVE))
