# tools/batch: `railflex batch` (Python 3: the sweep engine, local pool and Slurm arrays, aggregation,
# plots, HTML reports; docs/batch.md) and railflex-batch-check (the case loader's check of a point's
# overrides, C++ on librailflex).
BATCH_DIR := $(BUILD)/libexec/railflex
BATCH_PY := $(wildcard tools/batch/batchlib/*.py)
# The engine's interpreter, resolved once here: the shebang names python3's real executable with -S (the engine
# needs the standard library alone) instead of /usr/bin/env python3, which under pyenv is a shim costing about
# 0.2-0.3 s a start, plus 0.05-0.1 s for site's .pth files (docs/batch.md "Engines"). No python3: env, as written.
# batchlib is compiled here too: every start (each Slurm task) would compile it again where no __pycache__ can be
# written (PYTHONDONTWRITEBYTECODE=1, which sbatch passes on to the tasks, or a read-only install).
BATCH_PYTHON := $(shell python3 -c 'import sys; print(sys.executable)' 2>/dev/null)
$(BATCH_DIR)/railflex-batch: tools/batch/railflex-batch $(BATCH_PY)
	@mkdir -p $(BATCH_DIR)/batchlib
	cp $(BATCH_PY) $(BATCH_DIR)/batchlib/
	$(if $(BATCH_PYTHON),$(BATCH_PYTHON) -m compileall -q $(BATCH_DIR)/batchlib)
	$(if $(BATCH_PYTHON),sed '1s|^#!/usr/bin/env python3$$|#!$(BATCH_PYTHON) -S|' $< >$@,cp $< $@) && chmod +x $@
$(BATCH_DIR)/railflex-batch-check: $(BUILD)/obj/tools/batch/check_case.cpp.o $(ENGINE_SO)
	@mkdir -p $(dir $@)
	$(CXX) $< -o $@ $(CORE_LINK)
PROGRAMS += $(BATCH_DIR)/railflex-batch $(BATCH_DIR)/railflex-batch-check
