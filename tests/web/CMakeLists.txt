vox_test_suite(web LIBS vox::export vox::model ${OpenCV_LIBS})
