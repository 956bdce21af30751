vox_test_suite(core LIBS vox::core)
