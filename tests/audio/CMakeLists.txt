vox_test_suite(audio LIBS vox::audio)
