# VOX_SANITIZE: a GCC/Clang -fsanitize= list for every target, C and C++ (`make test-sanitize`
# uses "address,undefined", `make test-tsan` "thread"; docs/DEVELOPING.md "Sanitizers").
# Compile and link flags both, so the shared libraries, the CLI and every test carry the runtime.
set(VOX_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread (empty: none)")
if(VOX_SANITIZE)
  if(VOX_SANITIZE MATCHES "thread" AND VOX_SANITIZE MATCHES "address")
    message(FATAL_ERROR "VOX_SANITIZE=${VOX_SANITIZE}: thread and address sanitizers cannot be combined")
  endif()
  # Frame pointers: the reports' stacks are unwound fast and whole. No recovery: the first UBSan
  # report fails its test, so a report can never pass unnoticed in a green run.
  add_compile_options(-fsanitize=${VOX_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VOX_SANITIZE})
  message(STATUS "voxface: built with -fsanitize=${VOX_SANITIZE}")
endif()
