vox_test_suite(hmm LIBS vox::hmm vox_test_ranks)
