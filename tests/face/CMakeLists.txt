vox_test_suite(face LIBS vox::face)
