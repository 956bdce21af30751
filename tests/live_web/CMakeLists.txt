# libvoxface_live's web server and live page: HTTP and WebSocket on loopback, the page in headless Chromium.
vox_test_suite(live_web LIBS voxface_live)
