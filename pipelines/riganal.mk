# riganal: rig and sail analysis (chapter 5), boat.txtpb + lpp.pb to rig.pb.
RIGANAL ?= $(BIN)/riganal
STAGE_FILES += rig.pb

$(call outputs,rig.pb): $(OUT)/%/rig.pb: $(FLEET)/%/boat.txtpb $(OUT)/%/lpp.pb $(RIGANAL) $(call rules_read,riganal) \
                                         $(call stamp,riganal,$(RIGANAL) --rules $(RULES))
	@$(STAGE) $@ $(RUN) $(RIGANAL) $(FLEET)/$*/boat.txtpb $(OUT)/$*/lpp.pb --rules $(RULES_PB) -o $@
$(call rules_read,riganal): $(RULES_PB) $(RIGANAL)
	@$(call write_rules_read,$(RIGANAL))
