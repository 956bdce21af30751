vox_test_suite(synth LIBS vox::synth)
