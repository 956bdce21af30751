vox_test_suite(synth LIBS vox::synth)
# The AVX2 kernels are built on x86-64 with GCC or Clang (src/CMakeLists.txt): the dispatch test
# then requires them exactly when the CPU reports AVX2 and FMA.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_definitions(vox_synth_tests PRIVATE VOX_EXPECT_AVX2_BUILD)
endif()
