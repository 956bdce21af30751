vox_test_suite(hmm LIBS vox::hmm)
