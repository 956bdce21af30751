# vox::export for the controls' files (export/controls_files.h) the tests read back.
vox_test_suite(controls LIBS vox::controls vox::export)
