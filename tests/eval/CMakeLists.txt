vox_test_suite(eval LIBS vox::eval)
