# libFuzzer targets, one per parser (fuzz/README.md). Configured only with -DVOX_FUZZ=ON and clang
# (the top-level CMakeLists instruments every stage object for them), which is how
# `make test-sanitize` configures build-asan/: the suite's ASan + UBSan tests and these targets
# share its objects. `make fuzz` builds them all through the fuzz_all target.
add_custom_target(fuzz_all)

# vox_fuzz_target(NAME LIBS ...): fuzz/NAME.cpp linked with libFuzzer's main and only the stage
# libraries it needs; the binary goes to <build>/fuzz/NAME.
function(vox_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_all ${name})
endfunction()

vox_fuzz_target(fuzz_model LIBS vox::model)
vox_fuzz_target(fuzz_model_animate LIBS vox::model vox::runtime vox::audio vox::controls)
vox_fuzz_target(fuzz_feature_config LIBS vox::features)
vox_fuzz_target(fuzz_tracks LIBS vox::track)
vox_fuzz_target(fuzz_init_points LIBS vox::track)
vox_fuzz_target(fuzz_audio_raw LIBS vox::audio)
vox_fuzz_target(fuzz_audio_sndfile LIBS vox::audio)
vox_fuzz_target(fuzz_audio_ffmpeg LIBS vox::audio)
vox_fuzz_target(fuzz_video LIBS vox::video)
vox_fuzz_target(fuzz_provenance LIBS vox::pipeline vox::controls)
vox_fuzz_target(fuzz_cli_values LIBS vox::core vox::features vox::controls vox::export vox::hmm vox::synth vox::track)

# Not a fuzz target: writes the seeds the project's own code makes (fuzz/make-seeds.sh).
add_executable(fuzz_make_seeds ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE vox::model vox::features vox::track opencv_imgcodecs)
set_target_properties(fuzz_make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
