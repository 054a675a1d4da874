# core/fatigue: librailflex_fatigue.a, the fatigue engine and consumer (stress superposition, rainflow,
# S-N, Miner, life), used in-process by `railflex run`, by `railflex fatigue` and `railflex stats`.
# Public headers in core/fatigue/include/railflex/; turning_points.h is private.
CPPFLAGS += -Icore/fatigue/include
FATIGUE_LIB_SRC := core/fatigue/rainflow.c core/fatigue/sn_curve.c core/fatigue/equivalent.c \
  core/fatigue/stress_field.c core/fatigue/stress_csv.c core/fatigue/stress_binary.c \
  core/fatigue/fatigue_engine.c core/fatigue/fatigue_sink.c core/fatigue/sequence_check.c \
  core/fatigue/fatigue_results.c \
  core/fatigue/channels_csv.c core/fatigue/loadmap.cpp core/fatigue/signal_text.cpp
FATIGUE_LIB := $(BUILD)/lib/librailflex_fatigue.a
FATIGUE_LIB_OBJ := $(patsubst %,$(BUILD)/obj/%.o,$(FATIGUE_LIB_SRC))
# Users of the library link $(FATIGUE_LIB) $(FATIGUE_LDLIBS) (core/common, the C++ runtime for the TOML reader).
FATIGUE_LDLIBS := $(COMMON_LIB) -lpthread -lstdc++ -lm

# The per-node loops are written for the vectoriser; -O3 lets it unroll and vectorise them.
# -fno-math-errno lets sqrt vectorise (no errno is ever read here).
$(BUILD)/obj/core/fatigue/fatigue_engine.c.o $(BUILD)/obj/core/fatigue/rainflow.c.o: CFLAGS += -O3 -fno-math-errno
# Messages are cut to rf_error's length on purpose.
$(FATIGUE_LIB_OBJ): CFLAGS += -Wno-format-truncation
$(BUILD)/obj/core/fatigue/fatigue_results.c.o: $(REVISION_HEADER)
$(BUILD)/obj/core/fatigue/fatigue_results.c.o: CPPFLAGS += \
  -DRAILFLEX_BUILD_FLAGS='"$(OPT) -O3 -fno-math-errno (engine), toml11 $(shell dpkg-query -W -f='$${Version}' libtoml11-dev 2>/dev/null)"'

$(FATIGUE_LIB): $(FATIGUE_LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^
LIBRARIES += $(FATIGUE_LIB)
