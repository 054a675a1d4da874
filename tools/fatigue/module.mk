# tools/fatigue: the program railflex-fatigue (the fatigue consumer over LCM, from a log or a CSV; rainflow,
# damage, convert). The engine is core/fatigue; the live status message is lcmtypes/fatigue_status_t.lcm.
$(BUILD)/obj/tools/fatigue/live_status.c.o: $(BUILD)/gen/railflex_fatigue_status_t.h
FATIGUE_PROGRAM_OBJ := $(BUILD)/obj/tools/fatigue/main.c.o $(BUILD)/obj/tools/fatigue/live_status.c.o \
  $(BUILD)/obj/tools/fatigue/records.c.o
$(BUILD)/libexec/railflex/railflex-fatigue: $(FATIGUE_PROGRAM_OBJ) $(FATIGUE_LIB) $(RFLCM_LIB) $(COMMON_LIB)
	@mkdir -p $(dir $@)
	$(CXX) $(FATIGUE_PROGRAM_OBJ) $(FATIGUE_LIB) $(RFLCM_LIB) -llcm $(RPATH_LDFLAGS) $(FATIGUE_LDLIBS) -o $@
PROGRAMS += $(BUILD)/libexec/railflex/railflex-fatigue
