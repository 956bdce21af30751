vox_test_suite(audio_decode LIBS vox::audio)
