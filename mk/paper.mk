# The paper's experiments (docs/paper.md): Table 3, Figure 13's congestion map, Figures 9-11's
# blackout and RV drop and Figure 21's V2V error, on the demo corridor (intersections I-IV) and
# the generated 3-, 4- and 7-lane packs, written to reports/paper/ beside the paper's numbers.
# The eval runs are kept in reports/paper-runs/ (one folder per eval sweep): a stopped
# `make paper` goes on where it stopped, and a changed setting reruns only what it changes.
#   make paper               the full grid (about 10 min on an idle 2-core machine, docs/paper.md)
#   make paper-quick         one seed, short runs, a small grid (what make test runs on its own pack)
#   make paper-jobs          the runs not done yet as command lines (PAPER_JOBS_FILE) for a cluster;
#                            run them, then `make paper-jobs` again (twice: Table 3, blackout and
#                            drop need the no-light probe's congested demand), then `make paper`
# A learned policy joins go and queue by dropping its weights file into PAPER_POLICIES.
PAPER          := $(BIN)/paper
PAPER_PACKS    ?= demo 3-lane 4-lane 7-lane
PAPER_OUT      ?= reports/paper
PAPER_POLICIES ?= data/policies
PAPER_JOBS     ?= $(JOBS)
PAPER_JOBS_FILE ?= $(PAPER_OUT)-jobs.txt
PAPER_OPTIONS  ?=
PAPER_ARGS      = $(foreach p,$(PAPER_PACKS),--pack networks/$(p)) --policies $(PAPER_POLICIES) --jobs $(PAPER_JOBS) $(PAPER_OPTIONS)

.PHONY: paper paper-quick paper-jobs paper-tools

paper-tools: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target paper eval

paper: paper-tools $(foreach p,$(PAPER_PACKS),pack-$(p))
	$(PAPER) $(PAPER_ARGS) --out $(PAPER_OUT)
	@cat $(PAPER_OUT)/table3.md

paper-quick: paper-tools $(foreach p,$(PAPER_PACKS),pack-$(p))
	$(PAPER) $(PAPER_ARGS) --quick --out $(PAPER_OUT)-quick

paper-jobs: paper-tools $(foreach p,$(PAPER_PACKS),pack-$(p))
	$(PAPER) $(PAPER_ARGS) --out $(PAPER_OUT) --emit-jobs $(PAPER_JOBS_FILE)
