# vox_stage(NAME DEPS ...): one static library per pipeline stage, built from every .cpp in
# src/NAME/ and its subfolders one level down (src/track/mesh/: a tracker backend each), so a new
# source file or backend folder needs no CMake edit. Headers are included as "stage/file.h"
# relative to src/. DEPS lists only the stages (and packages) this stage really uses.
# RUNTIME marks the stages libvoxface holds (src/CMakeLists.txt): their vox:: functions keep
# default visibility so that libvoxface can export them, under its private version node
# (src/api/libvoxface.map), to libvoxface_train; every other stage stays hidden.
function(vox_stage name)
  cmake_parse_arguments(ARG "RUNTIME" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp ${PROJECT_SOURCE_DIR}/src/${name}/*/*.cpp)
  # The objects once, for two users: the stage's static library (tests, benchmarks) and the
  # shared library that holds them (libvoxface or libvoxface_train, src/CMakeLists.txt).
  # An object library's objects go only to the targets that link it directly, so the stages'
  # object libraries depend on each other's (for include paths and packages) and the static
  # libraries on each other's (for the objects).
  set(object_deps "")
  set(static_deps "")
  foreach(dep IN LISTS ARG_DEPS)
    if(dep MATCHES "^vox::(.+)$")
      list(APPEND object_deps vox_${CMAKE_MATCH_1}_objects)
      list(APPEND static_deps ${dep})
    else()
      list(APPEND object_deps ${dep})
    endif()
  endforeach()
  add_library(vox_${name}_objects OBJECT ${srcs})
  if(ARG_RUNTIME)
    # -fno-semantic-interposition: GCC may still inline and call directly within a file as it
    # does for hidden functions (nothing is meant to interpose vox:: functions), so the code
    # generated is what it was when these objects were hidden.
    set_target_properties(vox_${name}_objects PROPERTIES CXX_VISIBILITY_PRESET default)
    target_compile_options(vox_${name}_objects PRIVATE -fno-semantic-interposition)
  endif()
  target_include_directories(vox_${name}_objects PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(vox_${name}_objects PUBLIC ${object_deps})
  target_compile_definitions(vox_${name}_objects PUBLIC VOX_VERSION="${PROJECT_VERSION}")
  add_library(vox_${name} STATIC)
  target_link_libraries(vox_${name} PUBLIC vox_${name}_objects ${static_deps})
  add_library(vox::${name} ALIAS vox_${name})
endfunction()

# vox_test_suite(STAGE LIBS ...): tests/STAGE/*_test.cpp become one GoogleTest binary,
# vox_STAGE_tests, whose cases CTest discovers. Tests that read ../shared name "Shared" in
# their suite and skip with a message when it is absent.
function(vox_test_suite stage)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*_util.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(vox_${stage}_tests ${srcs})
  target_include_directories(vox_${stage}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(vox_${stage}_tests PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(vox_${stage}_tests PRIVATE
    VOX_SHARED_DIR="${VOX_SHARED_DIR}"
    VOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VOX_CLI_PATH="$<TARGET_FILE:voxface>")
  # VOX_CLI_PATH names the CLI without depending on it, so building one stage's tests does not
  # rebuild every stage; `make test` builds everything before CTest runs.
  gtest_discover_tests(vox_${stage}_tests
    PROPERTIES LABELS ${stage}
    DISCOVERY_TIMEOUT 60)
endfunction()
