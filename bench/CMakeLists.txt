# bench/bench_STAGE*.cpp -> one Google Benchmark binary each, linked to vox::STAGE.
# Run them with one thread (they are single-threaded) and record results in RESULTS.md.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# A live stream's end-to-end look-ahead on the public API (issue 24; RESULTS.md "Live").
add_executable(live_latency ${CMAKE_CURRENT_SOURCE_DIR}/live_latency.cpp)
target_link_libraries(live_latency PRIVATE voxface_live voxface_runtime)
foreach(src ${benches})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^bench_([a-z]+).*$" "\\1" stage ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vox::${stage} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VOX_SHARED_DIR="${VOX_SHARED_DIR}" VOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The tracker bench times the trackers on the drawn face with known motion (tests/support/).
if(TARGET bench_track)
  target_link_libraries(bench_track PRIVATE vox_test_support opencv_video)
endif()
# The head's render bench fits the default model's head (model stage) before timing.
if(TARGET bench_render_head)
  target_link_libraries(bench_render_head PRIVATE vox::model opencv_imgcodecs)
endif()
