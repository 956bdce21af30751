# Every voxface command line README.md and docs/*.md document, run against the built CLI
# (doc_commands.py; docs/DEVELOPING.md "Tests"), as docs/api.md's examples are built and run
# (cmake/VoxDocExamples.cmake): DocCommands on inputs it makes itself (espeak-ng speech, videos of
# the default model's face), DocCommandsShared on the lines that name ../shared, with five of its
# GRID clips (CTest's skip, exit 77, without them).
set(_vox_doc_commands python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_commands.py --voxface $<TARGET_FILE:voxface>
    --source ${PROJECT_SOURCE_DIR})
add_test(NAME DocCommands COMMAND ${_vox_doc_commands} --work ${CMAKE_CURRENT_BINARY_DIR}/local)
add_test(NAME DocCommandsShared
  COMMAND ${_vox_doc_commands} --part shared --shared ${VOX_SHARED_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/shared)
# About 60 s and 20 s of one core's time (CI: 2 cores); the limit leaves room for a loaded machine.
set_tests_properties(DocCommands DocCommandsShared PROPERTIES LABELS docs TIMEOUT 600)
set_tests_properties(DocCommandsShared PROPERTIES SKIP_RETURN_CODE 77)
