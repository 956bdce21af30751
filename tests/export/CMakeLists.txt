vox_test_suite(export LIBS vox::export)
