vox_test_suite(augment LIBS vox::augment)
