# The public training API (include/voxface/train.hpp) as a user of libvoxface_train.so sees it:
# the shared libraries only, for the same reason as tests/api.
vox_test_suite(api_train LIBS voxface_train)
