# vox::audio for the GRID check that lip opening follows the speech energy envelope;
# vox_test_support for the drawn face with known motion (tests/support/synthetic_face.h).
vox_test_suite(track LIBS vox::track vox::audio vox_test_support)
