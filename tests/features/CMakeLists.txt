vox_test_suite(features LIBS vox::features vox::audio)
