crossroads_unit_test(experiments SOURCES test_tables.cpp test_plan.cpp LIBS crossroads_experiments crossroads_test_support)
# The quick paper run (Settings quick_settings) on the tiny committed pack tests/eval/packs/cross:
# about 45 runs of 260 steps through the eval binary, under a minute on 2 cores.
crossroads_unit_test(paper_quick SOURCES test_paper_quick.cpp LIBS crossroads_experiments crossroads_test_support)
# It runs the eval command, so building the unit tests (make asan builds only those) builds eval.
add_dependencies(test_paper_quick eval)
