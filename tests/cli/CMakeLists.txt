vox_test_suite(cli LIBS vox::core vox::model Boost::headers)
add_test(NAME DocsOptionsPage
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/options_page_test.sh $<TARGET_FILE:voxface> ${PROJECT_SOURCE_DIR}/docs/options.md)
set_tests_properties(DocsOptionsPage PROPERTIES LABELS cli)

# The CLI's progress display (tools/voxface/progress.cpp) on a fake clock. A binary of its own: the
# CLI's code runs on the public API (libvoxface.so), which the suite above, on the stages' static
# libraries, must not link beside them.
add_executable(vox_cli_progress_tests progress_display_check.cpp ${PROJECT_SOURCE_DIR}/tools/voxface/progress.cpp)
target_include_directories(vox_cli_progress_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/voxface)
target_link_libraries(vox_cli_progress_tests PRIVATE voxface_runtime fmt::fmt GTest::gtest GTest::gtest_main)
gtest_discover_tests(vox_cli_progress_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
