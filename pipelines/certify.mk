# certify: time allowances, single and triple numbers, GPH, CDL (chapter 8),
# rated.pb to cert.pb with the certificate page (cert.html) and text
# (cert.txt), made together; a failed run leaves none of them.
CERTIFY ?= $(BIN)/certify
STAGE_FILES += cert.pb

$(call outputs,cert.pb): $(OUT)/%/cert.pb: $(OUT)/%/rated.pb $(OUT)/%/lpp.pb $(OUT)/%/rig.pb \
                                           $(FLEET)/%/boat.txtpb $(CERTIFY) $(RULES_PB) \
                                           $(call stamp,certify,$(CERTIFY) --rules $(RULES))
	@mkdir -p $(@D)
	@rm -f $(OUT)/$*/cert.html $(OUT)/$*/cert.txt
	@$(STAGE) $(OUT)/$*/cert.pb $(RUN) $(CERTIFY) $(OUT)/$*/rated.pb $(OUT)/$*/lpp.pb $(OUT)/$*/rig.pb \
	  $(FLEET)/$*/boat.txtpb --rules $(RULES_PB) -o $(OUT)/$*/cert.pb --html $(OUT)/$*/cert.html \
	  --text $(OUT)/$*/cert.txt || { rm -f $(OUT)/$*/cert.html $(OUT)/$*/cert.txt; exit 1; }
