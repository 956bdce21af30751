vox_test_suite(cli LIBS vox::core vox::model Boost::headers)
add_test(NAME DocsOptionsPage
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/options_page_test.sh $<TARGET_FILE:voxface> ${PROJECT_SOURCE_DIR}/docs/options.md)
set_tests_properties(DocsOptionsPage PROPERTIES LABELS cli)
