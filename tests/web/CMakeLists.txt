vox_test_suite(web LIBS vox::web vox::model ${OpenCV_LIBS})
