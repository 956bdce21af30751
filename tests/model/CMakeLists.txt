vox_test_suite(model LIBS vox::model)
