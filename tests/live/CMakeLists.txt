# libvoxface_live: JSON lines, raw PCM and FFmpeg input, VMC-protocol OSC on loopback (tests/live_web: the server and page).
vox_test_suite(live LIBS voxface_live PkgConfig::LIBLO nlohmann_json::nlohmann_json)
