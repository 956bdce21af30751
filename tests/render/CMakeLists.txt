vox_test_suite(render LIBS vox::render vox::head vox::model)
