# vox::export for the glTF writer (export/head_gltf.h) that head_gltf_test reads back.
vox_test_suite(head LIBS vox::head vox::model vox::export)
