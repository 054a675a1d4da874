# tools/job: `railflex job [CASE]`, the main job end to end (ride, body stresses, fatigue, pictures), a script
# with its load-plot helper, installed beside the other railflex-X programs. Its end-to-end test.
$(BUILD)/libexec/railflex/railflex-job: tools/job/railflex-job $(BUILD)/libexec/railflex/job_plot_loads.py
	@mkdir -p $(dir $@)
	install -m 755 $< $@
$(BUILD)/libexec/railflex/job_plot_loads.py: tools/job/job_plot_loads.py
	@mkdir -p $(dir $@)
	install -m 755 $< $@
PROGRAMS += $(BUILD)/libexec/railflex/railflex-job
TESTS += tests/job/test_job.sh tests/job/test_job_fe.sh tests/job/test_job_empty.sh tests/job/test_job_round_trip.sh \
  tests/job/test_job_distance.sh
CHECK_ALL_TESTS += tests/job/check_c80b_route.sh
$(BUILD)/libexec/railflex/railflex-job: $(BUILD)/libexec/railflex/job_distance.py $(BUILD)/libexec/railflex/job_case.py
$(BUILD)/libexec/railflex/job_distance.py $(BUILD)/libexec/railflex/job_case.py: $(BUILD)/libexec/railflex/%: tools/job/%
	@mkdir -p $(dir $@)
	install -m 755 $< $@
$(BUILD)/libexec/railflex/railflex-job: $(BUILD)/libexec/railflex/job_safety.py
$(BUILD)/libexec/railflex/job_safety.py: tools/job/job_safety.py
	@mkdir -p $(dir $@)
	install -m 755 $< $@
$(BUILD)/libexec/railflex/railflex-job: $(BUILD)/libexec/railflex/job_fe_body.py
$(BUILD)/libexec/railflex/job_fe_body.py: tools/job/job_fe_body.py
	@mkdir -p $(dir $@)
	install -m 755 $< $@
# The rigid-flexible variant (--body-model flexible, issue 13): the derived case and the summary beside the paper.
$(BUILD)/libexec/railflex/railflex-job: $(BUILD)/libexec/railflex/job_flexbody.py $(BUILD)/libexec/railflex/job_flex_summary.py
$(BUILD)/libexec/railflex/job_flexbody.py $(BUILD)/libexec/railflex/job_flex_summary.py: $(BUILD)/libexec/railflex/%: tools/job/%
	@mkdir -p $(dir $@)
	install -m 755 $< $@
# The job's default case, installed under share/railflex/cases/c80b/ so that `railflex job` without a case
# runs after make install (the job looks there when ./cases/c80b/ride.toml is absent; fe/make_c80b_fe.py is the
# FE body of its default stress source). The case names its
# profiles from the source tree (../../plugins/contact/profiles/); installed, they sit in share/railflex/profiles/.
JOB_CASE_DIR := $(BUILD)/share/railflex/cases/c80b
# (ride_empty.toml, the empty car, beside it: --set job.load_state=empty runs it)
$(JOB_CASE_DIR)/ride.toml $(JOB_CASE_DIR)/ride_empty.toml: $(JOB_CASE_DIR)/%.toml: cases/c80b/%.toml
	@mkdir -p $(dir $@)
	sed 's|"\.\./\.\./plugins/contact/profiles/|"../../profiles/|' $< > $@.tmp && mv $@.tmp $@
$(JOB_CASE_DIR)/%: cases/c80b/%
	@mkdir -p $(dir $@)
	cp $< $@
DATA_FILES += $(JOB_CASE_DIR)/ride.toml $(JOB_CASE_DIR)/ride_empty.toml $(JOB_CASE_DIR)/route_sample.toml $(JOB_CASE_DIR)/make_body.py $(JOB_CASE_DIR)/fe/make_c80b_fe.py
# --round-trip (docs/job.md "A round trip"): the two jobs' lives beside the one-history count
$(BUILD)/libexec/railflex/railflex-job: $(BUILD)/libexec/railflex/job_round_trip.py
$(BUILD)/libexec/railflex/job_round_trip.py: tools/job/job_round_trip.py
	@mkdir -p $(dir $@)
	install -m 755 $< $@
