# Test fixtures the track tests and the track benchmark share, kept out of the stage libraries
# users link: a drawn face with known landmarks and known warps (synthetic_face.h), so both can
# check and time the trackers against ground truth on the same sequence.
add_library(vox_test_support STATIC synthetic_face.cpp)
target_include_directories(vox_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vox_test_support PUBLIC vox::track)
# MPI ranks as threads of one process (thread_ranks.h), for the tests of what runs across ranks
# (core/collective.h's exchanges, EM on N ranks) in every build, MPI or not.
add_library(vox_test_ranks STATIC thread_ranks.cpp)
target_include_directories(vox_test_ranks PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vox_test_ranks PUBLIC vox::core Threads::Threads)
