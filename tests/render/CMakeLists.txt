vox_test_suite(render LIBS vox::render)
