# tests/engine: the engine's tests (issue 2), linked against librailflex; shared helpers in tests/support.
ENGINE_TEST_NAMES := test_oscillator test_rigid_body_modes test_energy test_pendulum_ida test_plugin_loading test_case_errors test_run_failures test_partial_jacobian test_frame_profile
ENGINE_TESTS := $(ENGINE_TEST_NAMES:%=$(BUILD)/tests/engine/%)
$(BUILD)/tests/engine/%: $(BUILD)/obj/tests/engine/%.cpp.o $(ENGINE_SO) $(PLUGINS)
	@mkdir -p $(dir $@)
	$(CXX) $< -o $@ $(CORE_LINK)
TESTS += $(ENGINE_TESTS)
# Broken plugins for test_plugin_loading, one defect each.
ENGINE_BAD_PLUGINS := $(foreach v,abi short noop noentry refuse fatal nan minor0 minor2 minor3 future statesfail v2in10,$(BUILD)/tests/engine/plugins/bad_$(v).so)
$(BUILD)/tests/engine/plugins/bad_%.so: tests/engine/bad_plugin.c core/include/railflex/plugin.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -fvisibility=hidden -DBAD_$* $(PLUGIN_LDFLAGS) $< -o $@
$(BUILD)/tests/engine/test_plugin_loading: $(ENGINE_BAD_PLUGINS)
$(BUILD)/tests/engine/bench_chain: $(BUILD)/obj/tests/engine/bench_chain.cpp.o $(ENGINE_SO) $(PLUGINS)
	@mkdir -p $(dir $@)
	$(CXX) $< -o $@ $(CORE_LINK)
BENCHES += $(BUILD)/tests/engine/bench_chain
$(BUILD)/tests/engine/test_run_failures: $(ENGINE_BAD_PLUGINS)
TESTS += tests/engine/test_symbols.sh
# The C80B ride over the whole route sample beside its vertical-only baseline (issue 11; DISTANCE_M shortens it).
BENCHES += tests/engine/bench_c80b_ride.sh
