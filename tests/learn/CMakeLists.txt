crossroads_unit_test(learn SOURCES test_reward.cpp test_nstep.cpp test_replay.cpp LIBS crossroads_learn crossroads_test_support)
# A short rollout on the tiny committed pack (tests/eval/packs/cross), in-process: seconds.
crossroads_unit_test(learn_rollout SOURCES test_rollout.cpp LIBS crossroads_learn crossroads_test_support)
