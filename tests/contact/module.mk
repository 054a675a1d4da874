# tests/contact: tests of the contact plugin (issue 5). C++ unit tests link the contact library; the
# mock-host test dlopens contact.so; the scripts run the tool and the solver on verification cases.
CONTACT_TEST_NAMES := test_kalker test_hertz test_creep_laws test_fastsim test_geometry test_profiles test_kinematics test_rail_motion test_critical_speed test_flange_climb
CONTACT_TEST_BINS := $(CONTACT_TEST_NAMES:%=$(BUILD)/tests/contact/%)
$(BUILD)/obj/tests/contact/%.cpp.o $(BUILD)/obj/tests/contact/%.c.o: CPPFLAGS += $(CONTACT_CPPFLAGS)
$(BUILD)/tests/contact/%: $(BUILD)/obj/tests/contact/%.cpp.o $(CONTACT_LIB) $(COMMON_LIB)
	@mkdir -p $(dir $@)
	$(CXX) $^ -o $@
$(BUILD)/tests/contact/test_plugin_mock: $(BUILD)/obj/tests/contact/test_plugin_mock.c.o $(BUILD)/lib/railflex/plugins/contact.so
	@mkdir -p $(dir $@)
	$(CC) $< -o $@ -ldl -lm
TESTS += $(CONTACT_TEST_BINS) $(BUILD)/tests/contact/test_plugin_mock tests/contact/test_tool.sh \
  tests/contact/test_hunting.sh tests/contact/test_curving.sh tests/contact/test_limit_cycle.sh \
  tests/contact/test_offset_wheelsets.sh tests/contact/test_flexible_track.sh tests/contact/test_quasi_static_track.sh \
  tests/contact/test_ramp_spin.sh
CHECK_ALL_TESTS += tests/contact/check_c80b_ramp.sh
