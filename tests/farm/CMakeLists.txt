# The farm test: the Slurm job-array front end (renderer/tools/slurm_render.sh) on a real,
# throwaway single-node Slurm (tests/farm/slurm_test.sh). Frame sharding itself is tested in
# tests/output.
# The Slurm job-array front end on a real single-node Slurm on localhost (ports 6817/6818), with
# this build's ndrender. ≈20–40 s. Select with `ctest -L slurm`, leave out with `ctest -LE slurm`.
# Exit 77 = skipped (Slurm not installed, or not root). One local Slurm per machine: RESOURCE_LOCK.
add_test(NAME FarmSlurmJobArray
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:ndrender> ${PROJECT_SOURCE_DIR})
set_tests_properties(FarmSlurmJobArray PROPERTIES
  TIMEOUT 300 LABELS "farm;slurm;integration" SKIP_RETURN_CODE 77 RESOURCE_LOCK local_slurm)
