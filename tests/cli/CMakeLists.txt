vox_test_suite(cli LIBS vox::core)
