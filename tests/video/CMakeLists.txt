vox_test_suite(video LIBS vox::video)
