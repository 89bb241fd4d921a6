# The policy runner's experiments on the demo corridor (README "make eval-demo"): tl, notl, go and
# queue over the RV rates (the waiting-time-against-RV-rate plot), and the blackout runs (signals
# for the first 100 measured steps, then off and RV control, without RVs and with 50% RVs, on 3
# seeds) with their plot.
# Everything lands in reports/eval-demo/. Override e.g. `make eval-demo EVAL_RATES=0,0.5,1 EVAL_SEEDS=3`
# (EVAL_SEEDS, EVAL_STEPS and EVAL_WARMUP are the rates sweep's; the blackout has its own below).
EVAL          := $(BIN)/eval
EVAL_PACK     ?= networks/demo
EVAL_OUT      ?= reports/eval-demo
EVAL_POLICIES ?= tl,notl,go,queue
EVAL_RATES    ?= 0,0.2,0.4,0.6,0.8,1
EVAL_STEPS    ?= 1000
EVAL_WARMUP   ?= 0
EVAL_SEEDS    ?= 1
# The blackout runs (README "make eval-demo"): signals for 100 measured steps, then off and `go`
# takes over, on a network the signals have already loaded (EVAL_BLACKOUT_WARMUP steps of
# signals before measuring; the pack starts empty at 16:00), for long enough that a gridlock can
# form (the paper: within 15 min of the lights going off), on 3 seeds, at 4.5x the pack's demand.
# Why 4.5x: at the pack's own demand (50-60 veh/h per incoming lane, data/demo/README.md) SUMO's
# right-of-way rules carry the unsignalised corridor (zone speed 9.1 m/s after the blackout), and
# 4.5x is the lowest demand tried at which the blackout without RVs congests on most seeds. Zone
# speed after the blackout, seeds 42-47 (congested < 1 m/s), tl without a blackout alongside:
#   4x:   no RVs 1.13 1.10 1.48 1.38 0.92 1.14 (1/6)  50% 0.71 1.63 1.58 1.54 1.37 1.38 (1/6)  tl 0/6
#   4.5x: no RVs 0.89 0.98 0.78 0.98 1.09 1.14 (4/6)  50% 1.17 1.06 1.25 0.41 1.22 1.27 (1/6)  tl 3/6
#   5x:   no RVs 0.58 0.40 0.53 0.61 0.62 0.61 (6/6)  50% 0.44 1.04 0.42 0.42 0.98 0.46 (5/6)  tl 6/6
# (4.5x, seeds 48-50: no RVs 1.12 0.53 0.73, 50% 1.03 1.14 0.60; 80% and 100% RVs, seeds 42-44:
# 1.57 1.46 1.51 and 2.06 2.48 2.17.) So the default seeds 42-44 show the paper's contrast, but it
# is not robust: the unsignalised corridor congests only where the signals reach 1 m/s too, and
# there a gridlock (junction 1001 over capacity, spilling back into 1002) forms by chance with 50%
# RVs as well (2 of 9 seeds, against 6 of 9 without RVs). EVAL_BLACKOUT counts from the start of
# the simulation, warm-up included.
EVAL_BLACKOUT_WARMUP ?= 600
EVAL_BLACKOUT ?= 700
EVAL_BLACKOUT_STEPS ?= 2400
EVAL_BLACKOUT_SEEDS ?= 3
EVAL_BLACKOUT_RATES ?= 0,0.5
EVAL_BLACKOUT_SCALE ?= 4.5
EVAL_JOBS     ?= $(JOBS)
EVAL_OPTIONS  ?=

$(EVAL): build
	@test -x $@ || { echo "$@ is missing: lib/eval or lib/policy did not build"; exit 1; }

eval-demo: $(EVAL_OUT)/rates/summary.json $(EVAL_OUT)/blackout/summary.json
	@echo "eval-demo: $(EVAL_OUT)/rates/report.html (waiting_vs_rv_rate.svg), $(EVAL_OUT)/blackout/report.html (waiting_over_time.svg)"
	@python3 -c "import json,sys; \
	  [print('  %-6s %3d%% RVs seed %-3d %-22s avg waiting %7.2f s, zone speed %5.2f m/s%s' % (r['policy'], round(r['rv_rate']*100), r['seed'], \
	   (r['event'] + '@' + str(r['event_step'])) if r['event'] else '', r['avg_waiting_time'], \
	   r['mean_speed_zone_after'] if r['mean_speed_zone_after'] is not None else r['mean_speed_zone'], \
	   ' (congested)' if r['congested'] else '')) for f in sys.argv[1:] for r in json.load(open(f))['runs']]" \
	  $(EVAL_OUT)/rates/summary.json $(EVAL_OUT)/blackout/summary.json

# The pack's rv-XXX folders come with its mix.json (mk/packs.mk).
$(EVAL_OUT)/rates/summary.json: $(EVAL_PACK)/mix.json $(EVAL)
	$(EVAL) --scenario $(EVAL_PACK) --policy $(EVAL_POLICIES) --rv-rate $(EVAL_RATES) --steps $(EVAL_STEPS) \
	  --warmup $(EVAL_WARMUP) --seeds $(EVAL_SEEDS) --jobs $(EVAL_JOBS) $(EVAL_OPTIONS) --out $(EVAL_OUT)/rates

$(EVAL_OUT)/blackout/summary.json: $(EVAL_PACK)/mix.json $(EVAL)
	$(EVAL) --scenario $(EVAL_PACK) --policy go --rv-rate $(EVAL_BLACKOUT_RATES) --warmup $(EVAL_BLACKOUT_WARMUP) \
	  --blackout-at $(EVAL_BLACKOUT) --steps $(EVAL_BLACKOUT_STEPS) --demand-scale $(EVAL_BLACKOUT_SCALE) \
	  --seeds $(EVAL_BLACKOUT_SEEDS) --jobs $(EVAL_JOBS) $(EVAL_OPTIONS) --out $(EVAL_OUT)/blackout
