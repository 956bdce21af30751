vox_test_suite(head LIBS vox::head vox::model)
