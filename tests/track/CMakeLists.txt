# vox::audio for the GRID check that lip opening follows the speech energy envelope.
vox_test_suite(track LIBS vox::track vox::audio)
