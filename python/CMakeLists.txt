# The Python bindings (docs/python.md): a package `voxface` built into build/python/voxface/, so
# `PYTHONPATH=build/python python3 -c "import voxface"` works without installing. Two extension
# modules, so that `import voxface` loads libvoxface alone (no OpenCV, dlib or FFmpeg video):
#   _voxface        Model, Motion, animate, features  -> voxface_runtime
#   _voxface_track  track                             -> voxface_train, imported on first use
# Everything comes from Debian packages (pybind11-dev python3-dev python3-numpy python3-pytest);
# the Debian ones are for /usr/bin/python3, not a pyenv or venv interpreter earlier on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the bindings are built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development NumPy)
if(NOT Python3_FOUND)
  message(FATAL_ERROR "VOX_BUILD_PYTHON is ON but ${Python3_EXECUTABLE} lacks its headers or numpy: "
                      "install python3-dev python3-numpy (scripts/install-deps) or configure with -DVOX_BUILD_PYTHON=OFF")
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "VOX_BUILD_PYTHON is ON but pybind11 was not found: install pybind11-dev "
                      "(scripts/install-deps) or configure with -DVOX_BUILD_PYTHON=OFF")
endif()
message(STATUS "voxface Python bindings for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

set(VOX_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/voxface)

# NO_EXTRAS: no LTO or stripping; the modules are thin shells whose work is in libvoxface, and
# LTO only doubles their link time on a 2-core box.
pybind11_add_module(_voxface MODULE NO_EXTRAS
  src/module.cpp src/model.cpp src/motion.cpp src/samples.cpp src/features.cpp src/stream.cpp)
target_link_libraries(_voxface PRIVATE voxface_runtime Python3::NumPy)
pybind11_add_module(_voxface_track MODULE NO_EXTRAS src/track_module.cpp)
target_link_libraries(_voxface_track PRIVATE voxface_train)

set_target_properties(_voxface _voxface_track PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${VOX_PYTHON_PACKAGE_DIR}
  # The build tree's libvoxface*.so, found without LD_LIBRARY_PATH; and, first, the module's own
  # folder, where `pip install .` puts the libraries beside it (setup.py).
  BUILD_RPATH "$ORIGIN;${CMAKE_BINARY_DIR}/lib")

# The pure-Python part of the package, copied next to the extensions at build time.
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxface/*.py)
set(copied "")
foreach(f IN LISTS py_files)
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${VOX_PYTHON_PACKAGE_DIR}/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${VOX_PYTHON_PACKAGE_DIR}/${n}
    DEPENDS ${f} COMMENT "python/voxface/${n}")
  list(APPEND copied ${VOX_PYTHON_PACKAGE_DIR}/${n})
endforeach()
add_custom_target(voxface_python ALL DEPENDS ${copied} _voxface _voxface_track)

if(VOX_BUILD_TESTS)
  # One CTest test per pytest case (python.FILE.CASE; a parametrised case runs all its parameters),
  # so that a case pytest skips (no espeak-ng, no ../shared) shows as skipped in CTest's summary
  # rather than inside one passing test. The cases are the module-level `def test_*` of each file,
  # read here; a new file or case re-runs cmake. VOX_BUILD_DIR is the build tree `pip install .`
  # takes the package from in test_pip_install (setup.py's VOXFACE_BUILD_DIR). pytest -q ends a run whose every case was
  # skipped with "N skipped in ..." on a line of its own ("1 passed, 1 skipped" otherwise), the
  # skip regex below. VOXFACE_CLI is the CLI they compare numbers with.
  file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  set(py_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VOXFACE_CLI=$<TARGET_FILE:voxface>;VOX_SHARED_DIR=${VOX_SHARED_DIR};PYTHONDONTWRITEBYTECODE=1;VOX_BUILD_DIR=${CMAKE_BINARY_DIR}")
  foreach(f IN LISTS py_tests)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
    get_filename_component(stem ${f} NAME_WE)
    file(STRINGS ${f} cases REGEX "^def test_[A-Za-z0-9_]+\\(")
    if(NOT cases)
      message(FATAL_ERROR "${f}: no test cases (module-level def test_...)")
    endif()
    foreach(line IN LISTS cases)
      string(REGEX REPLACE "^def (test_[A-Za-z0-9_]+)\\(.*" "\\1" case "${line}")
      add_test(NAME python.${stem}.${case}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${f}::${case}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python.${stem}.${case} PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT "${py_env}"
        SKIP_REGULAR_EXPRESSION "\n[0-9]+ skipped in [0-9.]+s")
    endforeach()
  endforeach()
endif()
