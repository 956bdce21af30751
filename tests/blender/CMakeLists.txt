# The Blender add-on (blender/voxface_blender/, docs/blender.md) in a background Blender: installed
# from a zip, it keys a mesh's 52 ARKit shape keys, imports the head with no target and keys a 2D
# rig's mouth-shape poses from the shared speech file, through the Python bindings and the CLI;
# its mapping survives a save and reload; a render of an open-mouth frame differs from a closed
# one; bad input is a report with nothing keyed. Skipped without Blender or ../shared.
add_test(NAME BlenderAddonShared.KeysShapeKeysTheHeadAndA2DRig
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run.sh $<TARGET_FILE:voxface> ${VOX_SHARED_DIR}
          ${CMAKE_BINARY_DIR}/python ${CMAKE_CURRENT_BINARY_DIR}/out)
set_tests_properties(BlenderAddonShared.KeysShapeKeysTheHeadAndA2DRig PROPERTIES
  SKIP_RETURN_CODE 77 LABELS blender TIMEOUT 600)
