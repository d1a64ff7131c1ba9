# certify: time allowances, single and triple numbers, GPH, CDL (chapter 8),
# rated.pb to cert.pb with the certificate page (cert.html) and text
# (cert.txt), made together; a failed run leaves none of them (run-stage.sh
# removes the pages with cert.pb: --with).
CERTIFY ?= $(BIN)/certify
# The issue date printed on every certificate (YYYY-MM-DD); none by default,
# so that reruns give the same files. A changed date remakes nothing by
# itself: clean the certificates first (rm $(OUT)/*/cert.pb).
ISSUE_DATE ?=
STAGE_FILES += cert.pb

$(call outputs,cert.pb): $(OUT)/%/cert.pb: $(OUT)/%/rated.pb $(OUT)/%/lpp.pb $(OUT)/%/rig.pb \
                                           $(FLEET)/%/boat.txtpb $(CERTIFY) $(call rules_read,certify) \
                                           $(call stamp,certify,$(CERTIFY) --rules $(RULES))
	@$(STAGE) --with $(OUT)/$*/cert.html --with $(OUT)/$*/cert.txt $(OUT)/$*/cert.pb \
	  $(RUN) $(CERTIFY) $(OUT)/$*/rated.pb $(OUT)/$*/lpp.pb $(OUT)/$*/rig.pb \
	  $(FLEET)/$*/boat.txtpb --rules $(RULES_PB) -o $(OUT)/$*/cert.pb --html $(OUT)/$*/cert.html \
	  --text $(OUT)/$*/cert.txt $(if $(ISSUE_DATE),--issue-date $(ISSUE_DATE))
$(call rules_read,certify): $(RULES_PB) $(CERTIFY)
	@$(call write_rules_read,$(CERTIFY))
