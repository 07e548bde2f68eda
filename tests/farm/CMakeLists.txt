# Farm tests: frame sharding (GoogleTest) and the Slurm job-array front end on a real,
# throwaway single-node Slurm (tests/farm/slurm_test.sh).
ndrender_add_gtest(farm_tests frame_selection_test.cpp)
