# Experiment files, the trainer (resume, determinism) and learning on the toy env.
sacher_add_test(test_experiments SHARDS 3 SOURCES test_experiment_config.cpp test_scores.cpp test_trainer.cpp LIBS sacher::experiments)
sacher_add_test(test_learning SHARDS 3 SOURCES test_learning.cpp LIBS sacher::experiments TIMEOUT 600)
# The command line on bad input, and a SIGKILLed experiment resumed to the same progress.csv.
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh $<TARGET_FILE:sacher>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME smoke_resume_after_sigkill
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/ci_resume_test.sh $<TARGET_FILE:sacher>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# 24 kills at moments spread over a smoke run (random, graceful, inside a checkpoint commit, the
# held-out evaluation, a trial's end and the report), each resumed: the rows of a straight run.
add_test(NAME smoke_kill_torture
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/ci_kill_test.sh $<TARGET_FILE:sacher>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_bad_input smoke_resume_after_sigkill smoke_kill_torture PROPERTIES TIMEOUT 900)
# Every table of docs/results/*/report, every results block of README and docs/*.md and every
# percentage in their prose is what the committed trial data give (scripts/results.py
# regenerate --check); results_prose tests that prose check on made-up files.
add_test(NAME results_regenerate
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/results.py --sacher $<TARGET_FILE:sacher> regenerate --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(results_regenerate PROPERTIES TIMEOUT 1200)
# COST: about their seconds in a clean CI run (2026-12-25: 117, 112, 68; only the order
# matters). ctest -j starts the costliest tests first, so that the
# long scripts run beside the short suites instead of after them (a fresh clone has no
# Testing/Temporary/CTestCostData.txt to order by).
set_tests_properties(results_regenerate PROPERTIES COST 117)
set_tests_properties(smoke_kill_torture PROPERTIES COST 112)
set_tests_properties(cli_bad_input PROPERTIES COST 68)
add_test(NAME results_prose
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_results_prose.py)
add_test(NAME collisions_script
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_collisions.py)
