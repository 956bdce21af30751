vox_test_suite(controls LIBS vox::controls vox::runtime)
