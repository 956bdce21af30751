vox_test_suite(pipeline LIBS vox::pipeline)
