# The C API's test, a C program (C99, pedantic), so the header is checked as C callers see it:
# no C++ types, no exception, only libvoxface.so linked. The header also compiles as C89.
enable_language(C)

add_executable(vox_capi_test capi_test.c)
set_target_properties(vox_capi_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(vox_capi_test PRIVATE voxface_runtime m)
if(VOX_FUZZ)
  # clang's UBSan runtime for C links lacks the C++ half (the vptr and function-type checks
  # compiled into libvoxface) and libstdc++ under it: the C program is linked as C++ there.
  set_target_properties(vox_capi_test PROPERTIES LINKER_LANGUAGE CXX)
endif()
# Three cases, three tests: the two that need another program (espeak-ng, the ffmpeg CLI) exit
# 77 without it, which CTest counts as skipped, not passed.
add_test(NAME CApi COMMAND vox_capi_test ${CMAKE_CURRENT_BINARY_DIR} core)
add_test(NAME CApiSpokenFile COMMAND vox_capi_test ${CMAKE_CURRENT_BINARY_DIR} spoken)
add_test(NAME CApiLogCallback COMMAND vox_capi_test ${CMAKE_CURRENT_BINARY_DIR} log-callback)
set_tests_properties(CApi CApiSpokenFile CApiLogCallback PROPERTIES LABELS capi TIMEOUT 120 SKIP_RETURN_CODE 77)

# voxface.h in C89 mode: a compile-only object, part of the test's build.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/c89_header.c "#include \"voxface/voxface.h\"\nint vox_c89_check(void) { return vf_version() != 0; }\n")
add_library(vox_capi_c89 OBJECT ${CMAKE_CURRENT_BINARY_DIR}/c89_header.c)
target_include_directories(vox_capi_c89 PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(vox_capi_c89 PROPERTIES C_STANDARD 90 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(vox_capi_c89 PRIVATE -Werror)
add_dependencies(vox_capi_test vox_capi_c89)
