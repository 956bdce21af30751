# The install tree as its users see it (tests/install/consumer_test.sh): needs the whole build
# (the CLI and both libraries), a C compiler, pkg-config and espeak-ng.
add_test(NAME InstallConsumer
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(InstallConsumer PROPERTIES LABELS install TIMEOUT 120)
