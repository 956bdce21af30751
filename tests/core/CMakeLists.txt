vox_test_suite(core LIBS vox::core vox_test_ranks)
