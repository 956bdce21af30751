# The public C++ API (and its C API's agreement with it) as a user of libvoxface.so sees it: the
# suite links the shared library only, never the stages' static libraries (the same objects
# twice in one program would break the one-definition rule).
vox_test_suite(api LIBS voxface_runtime)
