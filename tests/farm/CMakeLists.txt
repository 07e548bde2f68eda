# Farm tests: frame sharding (GoogleTest) and the Slurm job-array front end on a real,
# throwaway single-node Slurm (tests/farm/slurm_test.sh).
# Under the sanitizers, full stacks for allocations: LeakSanitizer can then match the suppression
# of OpenImageIO's leak on a truncated PNG (tests/lsan.supp, reached by FrameCheckTest), whose
# stack the fast unwinder loses in libstdc++.
set(_farm_env "")
if(NDRENDER_SANITIZE)
  set(_farm_env ASAN_OPTIONS "detect_leaks=1:abort_on_error=0:fast_unwind_on_malloc=0")
endif()
ndrender_add_gtest(farm_tests frame_selection_test.cpp frame_check_test.cpp stale_temporaries_test.cpp ${_farm_env})

# The Slurm job-array front end on a real single-node Slurm on localhost (ports 6817/6818), with
# this build's ndrender. ≈20–40 s. Select with `ctest -L slurm`, leave out with `ctest -LE slurm`.
# Exit 77 = skipped (Slurm not installed, or not root). One local Slurm per machine: RESOURCE_LOCK.
add_test(NAME FarmSlurmJobArray
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR})
set_tests_properties(FarmSlurmJobArray PROPERTIES
  TIMEOUT 300 LABELS "farm;slurm;integration" SKIP_RETURN_CODE 77 RESOURCE_LOCK local_slurm)
