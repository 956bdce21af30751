cmake_minimum_required(VERSION 3.25)
project(voxface VERSION 0.1.0 DESCRIPTION "Voice-driven facial animation (Brand & Shan, TR-98-20)" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Release by default: the EM and trajectory benchmarks are meaningless unoptimised.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# A unity build (CMake compiles each target's files in batches of 8, one translation unit a
# batch): a clean build takes about a third of the time (bench/RESULTS.md "CI"), because most of
# it was parsing the Eigen, OpenCV and dlib headers again for every small file. The code and
# what it computes are the same either way (the CLI's outputs and the trained default model are
# byte-identical). -DCMAKE_UNITY_BUILD=OFF for a tree where one file is edited and rebuilt often.
set(CMAKE_UNITY_BUILD ON CACHE BOOL "Compile each target's sources in batches (faster clean builds)")
# LLVM's lld (Debian: lld) where the compiler can use it, GNU ld otherwise: the build's 48 links
# take 18 s instead of 65 in the ASan build and 5 s instead of 18 in Release (bench/RESULTS.md
# "CI"), and CI links three builds. What is linked is the same objects and version script.
option(VOX_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(VOX_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld VOX_HAVE_LLD)
  if(VOX_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Every stage's objects also go into the shared libraries of the public API.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Only what is marked VOXFACE_API (include/voxface/export.h) leaves a shared library: the stages'
# internals stay private to libvoxface and libvoxface_train, which each hold the objects they use.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(VOX_BUILD_TESTS "Build the GoogleTest suites" ${PROJECT_IS_TOP_LEVEL})
option(VOX_BUILD_BENCHMARKS "Build the Google Benchmark binaries in bench/" ${PROJECT_IS_TOP_LEVEL})
option(VOX_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(VOX_BUILD_PYTHON "Build the Python bindings in python/ (pybind11; docs/python.md)" ON)
option(VOX_FUZZ "Build the libFuzzer targets in fuzz/ (clang++-14; `make fuzz`, fuzz/README.md)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VOX_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
include(cmake/VoxSanitize.cmake)
if(VOX_FUZZ)
  # libFuzzer exists only in clang. Every object is instrumented for coverage and built with
  # ASan + UBSan, and any UBSan report aborts (no recovery), so the fuzzer counts it as a crash.
  # Only the fuzz targets' link adds the fuzzer's main (fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VOX_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # libstdc++'s and Eigen's own bounds checks stay on (no NDEBUG: `make fuzz` builds
  # RelWithDebInfo at -O2 without it), to catch an index past a size but inside an allocation.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package (scripts/install-deps); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)            # header-only parts: Boost.Math lambert_w0 / lambert_wm1
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs objdetect video)
# What the stages link of OpenCV. Not imgcodecs: it brings GDAL and ~80 other shared libraries
# into every voxface process at start-up, for three PNG calls that libpng makes (src/video/png.h).
# The tests, benchmarks and fuzz seeds read and write pictures with imgcodecs and link it.
set(VOX_OPENCV_LIBS opencv_core opencv_imgproc)
# dlib's face detector and 68-point shape predictor (the dlib / hybrid tracker backends); the
# model file itself comes from libdlib-data and is read at run time.
find_package(dlib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale libswresample)
# The training perturbations' filters (src/augment/): atempo, resampling, band filters, noise.
pkg_check_modules(AVFILTER REQUIRED IMPORTED_TARGET libavfilter)
# libvoxface_live (issue 24): capture devices through libavdevice, VMC-protocol OSC through liblo.
pkg_check_modules(AVDEVICE REQUIRED IMPORTED_TARGET libavdevice)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)
find_package(Threads REQUIRED)
# Open MPI (Debian: libopenmpi-dev, openmpi-bin) for training and batch jobs across processes
# and machines (libvoxface_cluster, docs/scale-out.md). On when it is found; without it every
# command runs as one process, and libvoxface (the runtime) never links MPI either way.
# The C API, called from C++ (not MPI's deprecated C++ bindings).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(VOX_WITH_MPI "Share training and batch jobs among MPI ranks (needs Open MPI)" ${MPI_CXX_FOUND})
if(VOX_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "VOX_WITH_MPI is on but no MPI was found: install libopenmpi-dev openmpi-bin, or -DVOX_WITH_MPI=OFF")
endif()
message(STATUS "voxface: MPI ${VOX_WITH_MPI} (MPI ${MPI_CXX_VERSION})")
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SOXR REQUIRED IMPORTED_TARGET soxr)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# The phonetic stream's phone-loop decoder (src/phonetic/) and its en-us acoustic model, read at
# run time from the package's model directory.
# Debian's pocketsphinx.pc names /usr/include/sphinxbase, which the multiarch package moved
# under /usr/include/<triplet>/ (on the compiler's own path): an imported target would reject it,
# so the target keeps the include directories that exist.
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
pkg_get_variable(VOX_POCKETSPHINX_MODELDIR pocketsphinx modeldir)
add_library(vox_pocketsphinx INTERFACE)
foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(EXISTS "${dir}")
    target_include_directories(vox_pocketsphinx SYSTEM INTERFACE "${dir}")
  endif()
endforeach()
target_link_directories(vox_pocketsphinx INTERFACE ${POCKETSPHINX_LIBRARY_DIRS})
target_link_libraries(vox_pocketsphinx INTERFACE ${POCKETSPHINX_LIBRARIES})

# Where the shared reference data lives in CI and developer checkouts (absent in a user's clone).
set(VOX_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Path to the shared/ reference data")

include(cmake/VoxStage.cmake)
add_subdirectory(src)
add_subdirectory(tools/voxface)
# `cmake --install`: the libraries, the CLI, the public headers, the CMake and pkg-config files.
include(cmake/VoxInstall.cmake)

# Fixtures the tests and the benchmarks share (tests/support/), kept out of the stages' libraries.
if(VOX_BUILD_TESTS OR VOX_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)
endif()
if(VOX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  include(cmake/VoxDocExamples.cmake)
  vox_doc_examples(${PROJECT_SOURCE_DIR}/docs/api.md)
endif()
if(VOX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(VOX_FUZZ)
  add_subdirectory(fuzz)
endif()
# Last, so that its pytest suite is registered with CTest once testing is enabled.
if(VOX_BUILD_PYTHON)
  add_subdirectory(python)
endif()
