# tests/fuzz: a libFuzzer target per parser (issue 15), built with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer by `make fuzz` (FUZZ_SECONDS each, one process at a time), seed corpora from the
# shipped files; and, in make test, every seed and every input that ever made a target fail
# (tests/fuzz/regressions/TARGET/) replayed through the same harness built with gcc. docs/fuzzing.md.
FUZZ_CC  ?= clang-14
FUZZ_CXX ?= clang++-14
FUZZ_SECONDS ?= 60
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_DIR := $(BUILD)/fuzz
FUZZ_INC := -Icore/include -Icore/common/include -Icore/lcm/include -Icore/fatigue/include -Iplugins/track/lib \
  -I$(BUILD)/gen -Itests/fuzz -Icore/engine/include -Icore/mesh/include -Iplugins/contact/lib \
  $(shell pkg-config --cflags glib-2.0 2>/dev/null)

# name: sources (the harness first)
# the one list of targets (seeds.sh and replay.sh read it too)
FUZZ_TARGETS := $(shell cat tests/fuzz/targets)
FUZZ_STRESS_SRC := core/fatigue/stress_csv.c core/fatigue/stress_binary.c core/fatigue/stress_field.c core/common/atomic_file.c
FUZZ_LCM_SRC := core/lcm/consumer.c core/lcm/log_reader.c core/lcm/block_crc.c core/lcm/message_check.c core/lcm/channels.c core/common/crc32.c \
  $(BUILD)/gen/railflex_channel_block_t.c $(BUILD)/gen/railflex_channel_meta_t.c $(BUILD)/gen/railflex_run_status_t.c
FUZZ_SRC_stress_csv := tests/fuzz/fuzz_stress.c $(FUZZ_STRESS_SRC)
FUZZ_SRC_stress_binary := tests/fuzz/fuzz_stress_binary.c $(FUZZ_STRESS_SRC)
FUZZ_SRC_channels_csv := tests/fuzz/fuzz_channels_csv.c core/fatigue/channels_csv.c core/common/result_set.c core/common/atomic_file.c
FUZZ_SRC_lcm_log := tests/fuzz/fuzz_lcm_log.c $(FUZZ_LCM_SRC)
FUZZ_SRC_lcm_messages := tests/fuzz/fuzz_lcm_messages.c $(FUZZ_LCM_SRC)
FUZZ_SRC_loadmap := tests/fuzz/fuzz_loadmap.cpp core/fatigue/loadmap.cpp core/fatigue/sn_curve.c core/fatigue/equivalent.c \
  core/common/toml_depth.c core/common/toml_keys.cpp core/common/suggest.c
FUZZ_SRC_route := tests/fuzz/fuzz_route.cpp $(filter-out %/generator.c %/welch.c %/phasor.c %/aar_psd.c %/irregularity_csv.c %/prng.c,$(TRACK_LIB_SRCS)) \
  core/common/toml_depth.c core/common/toml_keys.cpp core/common/suggest.c
FUZZ_TOML_SRC := core/common/toml_depth.c core/common/toml_keys.cpp core/common/suggest.c
FUZZ_SRC_case := tests/fuzz/fuzz_case.cpp core/engine/case.cpp core/engine/case_frame.cpp core/engine/util.cpp \
  core/common/atomic_file.c core/common/json_out.c $(FUZZ_TOML_SRC)
FUZZ_PROFILE_SRC := plugins/contact/lib/profile_read.cpp plugins/contact/lib/profile_grid.cpp \
  plugins/contact/lib/contact_error.cpp core/common/suggest.c
FUZZ_SRC_profile_simpack := tests/fuzz/fuzz_profile_simpack.cpp $(FUZZ_PROFILE_SRC)
FUZZ_SRC_profile_table := tests/fuzz/fuzz_profile_table.cpp $(FUZZ_PROFILE_SRC)
FUZZ_SRC_nastran := tests/fuzz/fuzz_nastran.cpp $(MESH_SRC)
FUZZ_SRC_field_csv := tests/fuzz/fuzz_field_csv.cpp core/mesh/field_csv.cpp core/mesh/mesh.cpp core/mesh/bulk_card.cpp core/common/suggest.c
FUZZ_SRC_signal_text := tests/fuzz/fuzz_signal_text.c core/fatigue/signal_text.cpp
FUZZ_LIBS_case := -lglib-2.0
FUZZ_LIBS_lcm_log := -llcm
FUZZ_LIBS_lcm_messages := -llcm
FUZZ_LIBS_route := -lfftw3 -lm
# the replay programs link the normal build's libraries
FUZZ_REPLAY_LIBS_stress_csv := $(FATIGUE_LIB) $(COMMON_LIB) -lm
FUZZ_REPLAY_LIBS_stress_binary := $(FUZZ_REPLAY_LIBS_stress_csv)
FUZZ_REPLAY_LIBS_channels_csv := $(FUZZ_REPLAY_LIBS_stress_csv)
FUZZ_REPLAY_LIBS_loadmap := $(FUZZ_REPLAY_LIBS_stress_csv)
FUZZ_REPLAY_LIBS_signal_text := $(FUZZ_REPLAY_LIBS_stress_csv)
FUZZ_REPLAY_LIBS_lcm_log := $(RFLCM_LIB) $(COMMON_LIB) -llcm -lm
FUZZ_REPLAY_LIBS_lcm_messages := $(FUZZ_REPLAY_LIBS_lcm_log)
FUZZ_REPLAY_LIBS_route := $(TRACK_LIB) $(TRACK_LIBS)
FUZZ_REPLAY_LIBS_case := $(BUILD)/obj/core/engine/case.cpp.o $(BUILD)/obj/core/engine/case_frame.cpp.o \
  $(BUILD)/obj/core/engine/util.cpp.o $(COMMON_LIB) -lglib-2.0
FUZZ_REPLAY_LIBS_profile_simpack := $(CONTACT_LIB) $(COMMON_LIB) -lm
FUZZ_REPLAY_LIBS_profile_table := $(FUZZ_REPLAY_LIBS_profile_simpack)
FUZZ_REPLAY_LIBS_nastran := $(MESH_LIB) $(COMMON_LIB) -lm
FUZZ_REPLAY_LIBS_field_csv := $(MESH_LIB) $(COMMON_LIB) -lm
# seeds: the shipped inputs of each parser (the fuzz build writes the binary and log seeds itself)
FUZZ_SEEDS_stress_csv := cases/demo/fatigue/stresses.csv
FUZZ_SEEDS_channels_csv := cases/demo/fatigue/channels.csv
FUZZ_SEEDS_loadmap := cases/demo/fatigue/loadmap.toml
FUZZ_SEEDS_route := cases/c80b/route_sample.toml cases/verification/curve_r1000_route.toml

# the sanitized objects
$(FUZZ_DIR)/obj/%.c.o: %.c | $(LCMTYPES_C_HEADERS)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -g -O1 $(FUZZ_SAN) -fsanitize=fuzzer-no-link -D_DEFAULT_SOURCE -D_GNU_SOURCE $(FUZZ_INC) $(FUZZ_DEFS) -c $< -o $@
$(FUZZ_DIR)/obj/%.cpp.o: %.cpp
	@mkdir -p $(dir $@)
	$(FUZZ_CXX) -std=c++17 -g -O1 $(FUZZ_SAN) -fsanitize=fuzzer-no-link $(FUZZ_INC) $(FUZZ_DEFS) -c $< -o $@
define FUZZ_TARGET_RULES
$(FUZZ_DIR)/fuzz_$(1): $$(patsubst %,$(FUZZ_DIR)/obj/%.o,$$(FUZZ_SRC_$(1)))
	$(FUZZ_CXX) $(FUZZ_SAN) -fsanitize=fuzzer $$^ $$(FUZZ_LIBS_$(1)) -o $$@
# the replay program of make test: the same harness, gcc, no sanitizer, the library objects of the normal build
$(BUILD)/tests/fuzz/replay_$(1): $(BUILD)/obj/$$(firstword $$(FUZZ_SRC_$(1))).o $(BUILD)/obj/tests/fuzz/replay_main.c.o \
		$$(filter %.a %.o,$$(FUZZ_REPLAY_LIBS_$(1)))
	@mkdir -p $$(dir $$@)
	$(CXX) $$(filter %.o,$$^) $$(filter-out %.o,$$(FUZZ_REPLAY_LIBS_$(1))) -o $$@
endef
$(foreach t,$(FUZZ_TARGETS),$(eval $(call FUZZ_TARGET_RULES,$(t))))
$(BUILD)/obj/tests/fuzz/%.o: CPPFLAGS += -Iplugins/track/lib -Itests/fuzz -Iplugins/contact/lib
$(patsubst %,$(BUILD)/obj/tests/fuzz/fuzz_%.c.o,lcm_log lcm_messages): | $(LCMTYPES_C_HEADERS)

FUZZ_REPLAYS := $(patsubst %,$(BUILD)/tests/fuzz/replay_%,$(FUZZ_TARGETS))
tests/fuzz/replay.sh: $(FUZZ_REPLAYS) $(BUILD)/bin/railflex $(BUILD)/libexec/railflex/railflex-run
TESTS += tests/fuzz/replay.sh
CHECK_ALL_TESTS += tests/fuzz/smoke.sh
tests/fuzz/smoke.sh: $(patsubst %,$(FUZZ_DIR)/fuzz_%,$(FUZZ_TARGETS))

fuzz: everything $(patsubst %,$(FUZZ_DIR)/fuzz_%,$(FUZZ_TARGETS))
	@BUILD=$(BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run.sh $(FUZZ_TARGETS)
fuzz-build: $(patsubst %,$(FUZZ_DIR)/fuzz_%,$(FUZZ_TARGETS))
.PHONY: fuzz fuzz-build
# the fuzz builds need clang and its sanitizer and libFuzzer runtimes
APT_PACKAGES += clang-14 libclang-rt-14-dev
