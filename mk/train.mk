# The learned RV policy (README "make train", docs/train.md): `train` on the packs below, then the
# result and its training record copied into data/policies/$(TRAIN_NAME)/ (policy.pt for
# `eval --policy torch:data/policies/$(TRAIN_NAME)/policy.pt`, train.json with the command, seed
# and time, curve.csv, report.html). A policy in data/policies/ comes from this target only.
# The network is 97-128-128-128-2, not the paper's 3 x 512: acting through Eigen (Net::to_mlp) it
# runs at 0.93-0.97 of go's vehicle-steps per second, 3 x 512 at 0.62-0.70 (bench/policy.sh); --hidden
# 512,512,512 trains the paper's size.
# Demands: 1, 1.5 and 2x the packs' flows, the congested demands `make paper` finds (demo 1x,
# 3-lane 1.5x, 4- and 7-lane 2x: reports/paper/congested_demand.csv), each drawn for every pack.
# --lambda-global 1 adds the zone's waiting to the paper's reward (docs/train.md): with the
# paper's reward alone 300 rounds gave a policy that waits more than go. The whole target takes
# about 3.5 minutes here (2026-12-25: the rollout workers live for the run, docs/train.md). data/policies/$(TRAIN_NAME)/ is committed: it misses issue 16's bar
# (docs/train.md), and is there so that make paper runs a learned policy.
TRAIN          := $(BIN)/train
TRAIN_PACKS    ?= demo $(GENERATED)
TRAIN_NAME     ?= wang2024-dqn
TRAIN_OUT      ?= reports/train
TRAIN_SEED     ?= 1
TRAIN_JOBS     ?= 2
TRAIN_RATES    ?= 0.5:1:0.1
TRAIN_DEMAND   ?= 1,1.5,2
TRAIN_OPTIONS  ?= --hidden 128,128,128 --rounds 300 --lambda-global 1 --episode-steps 600 --episode-warmup 100 \
                  --updates-per-round 1000 --target-update 2000 --learn-start 5000 --epsilon-fraction 0.4 \
                  --eval-every 5 --checkpoint-every 25
TRAIN_POLICY   := data/policies/$(TRAIN_NAME)

$(TRAIN): build
	@test -x $@ || { echo "$@ is missing: libtorch-dev is not installed (scripts/install-deps.sh), so train was not built"; exit 1; }

train: $(TRAIN) $(foreach p,$(TRAIN_PACKS),networks/$(p)/mix.json)
	$(TRAIN) $(foreach p,$(TRAIN_PACKS),--scenario networks/$(p)) --rv-rates $(TRAIN_RATES) --demand-scale $(TRAIN_DEMAND) \
	  --seed $(TRAIN_SEED) --jobs $(TRAIN_JOBS) $(TRAIN_OPTIONS) --out $(TRAIN_OUT)
	rm -rf $(TRAIN_POLICY).new && mkdir -p $(TRAIN_POLICY).new
	cp $(TRAIN_OUT)/policy.pt $(TRAIN_OUT)/train.json $(TRAIN_OUT)/curve.csv $(TRAIN_OUT)/report.html $(TRAIN_POLICY).new/
	rm -rf $(TRAIN_POLICY) && mv $(TRAIN_POLICY).new $(TRAIN_POLICY)
	@echo "train: $(TRAIN_POLICY)/policy.pt (record: $(TRAIN_POLICY)/train.json, curve: $(TRAIN_POLICY)/report.html)"
