vox_test_suite(track LIBS vox::track)
