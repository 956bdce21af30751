vox_test_suite(export LIBS vox::export Boost::headers)
# The Rhubarb goldens regenerated from Rhubarb's own analysis (tests/data/rhubarb/make-goldens.mjs:
# the WebAssembly port on a ../shared GRID clip) must equal the committed files; skipped (77)
# without ../shared or the port (scripts/install-deps). About 15 s, most of it loading the port.
add_test(NAME RhubarbGoldensShared
  COMMAND sh -c "command -v node >/dev/null || { echo 'node not installed (scripts/install-deps): skipped'; exit 77; }; exec node \"$0\" --check \"$1\""
          ${PROJECT_SOURCE_DIR}/tests/data/rhubarb/make-goldens.mjs ${VOX_SHARED_DIR})
set_tests_properties(RhubarbGoldensShared PROPERTIES LABELS export SKIP_RETURN_CODE 77 TIMEOUT 120)
