# tests/fatigue: the fatigue library's tests (issue 6 tests 1-5), the end-to-end runs through the consumer,
# bad input, live against log; valgrind in check-all; the benchmark.
FATIGUE_TEST_NAMES := rainflow sn_damage equivalent engine formats sequence
$(BUILD)/tests/fatigue/test_%: $(BUILD)/obj/tests/fatigue/test_%.c.o $(FATIGUE_LIB) $(COMMON_LIB)
	@mkdir -p $(dir $@)
	$(CXX) $< $(FATIGUE_LIB) $(FATIGUE_LDLIBS) -o $@
TESTS += $(patsubst %,$(BUILD)/tests/fatigue/test_%,$(FATIGUE_TEST_NAMES)) tests/fatigue/end_to_end.sh tests/fatigue/bad_input.sh \
  tests/fatigue/hardening.sh tests/fatigue/sequence.sh \
  tests/fatigue/live_vs_log.sh
CHECK_ALL_TESTS += tests/fatigue/valgrind.sh

$(BUILD)/tests/fatigue/read_status: $(BUILD)/obj/tests/fatigue/read_status.c.o $(BUILD)/obj/gen/railflex_fatigue_status_t.c.o
	@mkdir -p $(dir $@)
	$(CC) $^ -llcm -o $@
$(BUILD)/obj/tests/fatigue/read_status.c.o: $(BUILD)/gen/railflex_fatigue_status_t.h
# the live test decodes the status messages with it (and replays logs with the lcm tests' log editor)
tests/fatigue/live_vs_log.sh: $(BUILD)/tests/fatigue/read_status $(BUILD)/tests/lcm/log_edit

# Benchmark
$(BUILD)/bench/fatigue_bench: $(BUILD)/obj/tests/fatigue/bench_fatigue.c.o $(FATIGUE_LIB) $(COMMON_LIB)
	@mkdir -p $(dir $@)
	$(CXX) $< $(FATIGUE_LIB) $(FATIGUE_LDLIBS) -o $@
$(BUILD)/obj/tests/fatigue/bench_fatigue.c.o: CFLAGS += -O3
BENCHES += $(BUILD)/bench/fatigue_bench
