vox_test_suite(runtime LIBS vox::runtime)
