vox_test_suite(phonetic LIBS vox::phonetic vox::audio)
