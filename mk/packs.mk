# Scenario packs and their GEH reports (docs/make-targets.md).
#
# A pack is networks/<name>/ (reconstruct: net, movements, counts, routes, tls, manifest; then
# mix: rv-000 ... rv-100 and mix.json); its report is reports/<name>/ (geh-report). Every step is a
# file target on its inputs and on the command that makes it, so a second `make packs` does
# nothing and `make -j` builds packs in parallel. A GEH report that misses the acceptance
# (geh-report exit 5) fails the make and is retried next time (.DELETE_ON_ERROR drops its
# summary.json; the rest of the report stays for reading).
.DELETE_ON_ERROR:

# The period every pack covers (the counts hold a whole day; the evening peak keeps packs and
# simulations small). `make packs PACK_BEGIN=00:00 PACK_END=24:00` builds whole days.
PACK_BEGIN ?= 16:00
PACK_END   ?= 18:00
PACK_RATES ?= 0,0.05,0.1,0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5,0.55,0.6,0.65,0.7,0.75,0.8,0.85,0.9,0.95,1
PACK_SEED  ?= 42
# Extra options for every reconstruct run (e.g. PACK_RECONSTRUCT_OPTIONS=--calibrate).
PACK_RECONSTRUCT_OPTIONS ?=
PACK_WORK  := $(BUILD)/packs

CHATT     := $(SHARED)/data/chattanooga_shallowford
GENERATED := 3-lane 4-lane 7-lane
PACKS     := demo $(GENERATED) $(if $(wildcard $(CHATT)/tmc_15min_long.csv),chattanooga)

RECONSTRUCT := $(BIN)/reconstruct
MIX         := $(BIN)/mix
GEH_REPORT  := $(BIN)/geh-report
PERIOD      := -b $(PACK_BEGIN) -e $(PACK_END)

.PHONY: packs demo pack-tools $(addprefix pack-,$(PACKS))

packs: pack-tools $(addprefix pack-,$(PACKS))
	@echo "packs: $(foreach p,$(PACKS),networks/$(p))"

$(foreach p,$(PACKS),$(eval pack-$(p): networks/$(p)/mix.json reports/$(p)/summary.json))

demo: pack-tools pack-demo
	@echo "demo pack: networks/demo"
	@echo "RV rates written: $$(cd networks/demo && ls -d rv-[0-9][0-9][0-9] | tr '\n' ' ')"
	@python3 -c "import json,sys; s=json.load(open(sys.argv[1])); g=lambda k: s.get(k, float('nan')); \
	  print('GEH summary (%s, %s-%s): GEH < 5 for %.1f%% of %s movement-intervals (< 3: %.1f%%, < 10: %.1f%%), mean GEH %.2f, max %.2f, GEH of the total %.2f; %s simulated vs %s observed counted vehicles, %s teleports; acceptance %s' % ( \
	  sys.argv[1], s.get('begin'), s.get('end'), 100 * g('share_geh_below_5'), s.get('movement_intervals'), 100 * g('share_geh_below_3'), \
	  100 * g('share_geh_below_10'), g('mean_geh'), g('max_geh'), g('total_geh'), s.get('simulated_vehicles'), s.get('observed_vehicles'), \
	  s.get('teleports'), 'passed' if s.get('acceptance', {}).get('passed') else 'NOT passed'))" reports/demo/summary.json

# Only the three commands the packs need are built (not the tests: `make build` does all).
# pack-tools is phony, so these recipes run every time, but a command that was not relinked
# keeps its time stamp and the packs stay up to date.
pack-tools: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target reconstruct mix geh-report

$(RECONSTRUCT) $(MIX) $(GEH_REPORT): pack-tools
	@test -x $@ || { echo "$@ is missing: its module has not landed or did not build"; exit 1; }

# --- reconstruct: one rule per kind of input -------------------------------------------------
networks/demo/manifest.json: data/demo/demo.osm.xml data/demo/counts.csv data/demo/sites.csv $(RECONSTRUCT)
	$(RECONSTRUCT) --map data/demo/demo.osm.xml --counts data/demo/counts.csv --sites data/demo/sites.csv \
	  $(PERIOD) $(PACK_RECONSTRUCT_OPTIONS) --out networks/demo

# The generated intersections: netgenerate first (its options are the committed netgcfg).
$(PACK_WORK)/%.net.xml: data/generated/%/netgenerate.netgcfg
	@mkdir -p $(PACK_WORK)
	netgenerate -c $< -o $@.tmp.net.xml && mv $@.tmp.net.xml $@

$(addprefix networks/,$(addsuffix /manifest.json,$(GENERATED))): networks/%/manifest.json: \
    $(PACK_WORK)/%.net.xml data/generated/%/counts.csv data/generated/%/sites.csv $(RECONSTRUCT)
	$(RECONSTRUCT) --net $(PACK_WORK)/$*.net.xml --counts data/generated/$*/counts.csv \
	  --sites data/generated/$*/sites.csv $(PERIOD) $(PACK_RECONSTRUCT_OPTIONS) --out networks/$*

# The real corridor, read where it lies (never copied in). Its count sites are the GRIDSMART ids;
# intersections.csv names their OSM nodes and Synchro INTIDs, and the site list is derived from it
# here. The pack runs the field's Synchro timing with its stop-bar lanes and its IdealFlow as
# the drivers' saturation flow (--signals), the splits re-timed for the counted PM flows
# (--resplit: the file is one design plan made for older volumes), a 30 min warm-up driven by
# the 15:30-16:00 counts (--warmup: the network is loaded when the compared period starts), and
# up to 3 calibration rounds (the best is kept). Lifestyle Way is signalised in the field but not
# tagged in OSM; reconstruct makes it a traffic light because the timing file times it.
CHATT_CALIBRATE ?= 3
CHATT_WARMUP ?= 1800

$(PACK_WORK)/chattanooga-sites.csv: $(CHATT)/intersections.csv
	@mkdir -p $(PACK_WORK)
	python3 scripts/chattanooga_sites.py $< $@.tmp && mv $@.tmp $@

networks/chattanooga/manifest.json: $(CHATT)/osm/shallowford.osm.xml $(CHATT)/tmc_15min_long.csv \
    $(CHATT)/signal/Synchro_signal.csv $(PACK_WORK)/chattanooga-sites.csv $(RECONSTRUCT)
	$(RECONSTRUCT) --map $(CHATT)/osm/shallowford.osm.xml --counts $(CHATT)/tmc_15min_long.csv \
	  --sites $(PACK_WORK)/chattanooga-sites.csv --signals $(CHATT)/signal/Synchro_signal.csv \
	  --resplit --warmup $(CHATT_WARMUP) --calibrate $(CHATT_CALIBRATE) $(PERIOD) $(PACK_RECONSTRUCT_OPTIONS) --out networks/chattanooga

# --- mix and the GEH report: the same for every pack -----------------------------------------
networks/%/mix.json: networks/%/manifest.json $(MIX)
	$(MIX) --scenario networks/$* --rv-rates $(PACK_RATES) --seed $(PACK_SEED)

reports/%/summary.json: networks/%/manifest.json $(GEH_REPORT)
	@$(GEH_REPORT) --scenario networks/$* --out reports/$*; rc=$$?; \
	  if [ $$rc -eq 5 ]; then echo "reports/$*: GEH acceptance not met (see reports/$*/report.md)"; fi; \
	  exit $$rc

# Placeholder until the runner's mk/eval.mk lands (it defines eval-demo itself).
ifeq ($(wildcard mk/eval.mk),)
eval-demo: demo
	@echo "eval-demo: the policy runner is not built yet"
endif
