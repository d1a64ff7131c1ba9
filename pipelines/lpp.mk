# lpp: the Lines Processing Program (chapter 4), hull.pb + boat.txtpb to lpp.pb.
LPP ?= $(BIN)/lpp
STAGE_FILES += lpp.pb

$(call outputs,lpp.pb): $(OUT)/%/lpp.pb: $(OUT)/%/hull.pb $(FLEET)/%/boat.txtpb $(LPP) $(call rules_read,lpp) \
                                         $(call stamp,lpp,$(LPP) --rules $(RULES))
	@$(STAGE) $@ $(RUN) $(LPP) $(OUT)/$*/hull.pb $(FLEET)/$*/boat.txtpb --rules $(RULES_PB) -o $@
$(call rules_read,lpp): $(RULES_PB) $(LPP)
	@$(call write_rules_read,$(LPP))
