# Issue 26, the CLI across processes (docs/scale-out.md): batch jobs on threads and ranks
# (batch.sh: espeak-ng speech and damaged files) and, with Open MPI, training under mpirun on
# the shared GRID clips (mpi_train.sh: byte-identical models on 1, 2 and 4 ranks, a killed rank,
# --checkpoint's resume). EM on ranks in-process: tests/hmm/distributed_em_test.cpp.
add_test(NAME ClusterBatch.WritesEveryGoodInputReportsTheBadAndResumes
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/batch.sh $<TARGET_FILE:voxface> ${CMAKE_CURRENT_BINARY_DIR}/batch
          $<BOOL:${VOX_WITH_MPI}>)
set_tests_properties(ClusterBatch.WritesEveryGoodInputReportsTheBadAndResumes PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 600)
if(VOX_WITH_MPI)
  add_test(NAME ClusterMpiShared.TrainIsByteIdenticalOnAnyRanksAndResumesAKilledJob
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_train.sh $<TARGET_FILE:voxface> ${VOX_SHARED_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/train)
  set_tests_properties(ClusterMpiShared.TrainIsByteIdenticalOnAnyRanksAndResumesAKilledJob PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
