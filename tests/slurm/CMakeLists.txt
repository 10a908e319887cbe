# The Slurm launcher is torch-free: its source is compiled straight into the test.
sacher_add_test(test_slurm SOURCES test_slurm.cpp ${PROJECT_SOURCE_DIR}/experiments/src/slurm.cpp
                LIBS sacher::core)
target_include_directories(test_slurm PRIVATE ${PROJECT_SOURCE_DIR}/experiments/include)
