# vox::audio: the MP4 audio probe (mp4_audio_probe.h) decodes what the writer muxed.
vox_test_suite(render LIBS vox::render vox::head vox::model vox::audio opencv_imgcodecs)
