# opencv_imgcodecs: the PNG codec is checked against it (png_test.cpp).
vox_test_suite(video LIBS vox::video opencv_imgcodecs)
