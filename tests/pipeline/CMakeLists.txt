# vox::preview for the MP4 previews animate writes (animate_cli_test, mp4_audio_test).
vox_test_suite(pipeline LIBS vox::pipeline vox::preview)
