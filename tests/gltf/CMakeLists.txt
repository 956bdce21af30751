# The glTF checks: a file voxface writes is read as meant by the tools users use, Khronos'
# glTF-Validator, Blender's importer and three.js in a browser (README.md beside this file).
# Each check is a CTest test that skips (77) when its tool is absent: node and tools/js for the
# validator, blender, chromium with node and tools/js for three.js (scripts/install-deps).
find_program(VOX_NODE node)
find_program(VOX_GLTF_PYTHON3 python3 HINTS /usr/bin)  # the system's, not a version manager's shim
set(VOX_GLTF_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# A command that runs the node script SCRIPT, or says why not and skips when node is absent.
function(_vox_gltf_node out script)
  if(VOX_NODE)
    set(${out} ${VOX_NODE} ${VOX_GLTF_DIR}/${script} PARENT_SCOPE)
  else()
    set(${out} sh -c "echo 'SKIP: node is not installed (needed for ${script})' && exit 77" PARENT_SCOPE)
  endif()
endfunction()

# vox_gltf_checks(NAME <Name> FIXTURE <fixture> FILE <path.glb|.gltf>): the three checks of the
# file that the tests of FIXTURE write, named for what they need:
#   GltfValidator.<Name>HasNoErrorsOrWarnings          node + tools/js
#   GltfBlender.<Name>ImportsShapeKeysAndAnimation     blender
#   GltfThreeChromium.<Name>RendersAndAnimates         chromium + node + tools/js
# The three.js check leaves its two PNGs and its figures in <build>/tests/gltf/three-<Name>/.
function(vox_gltf_checks)
  cmake_parse_arguments(ARG "" "NAME;FIXTURE;FILE" "" ${ARGN})
  _vox_gltf_node(validate validate_gltf.mjs)
  _vox_gltf_node(three three_gltf_check.mjs)
  add_test(NAME GltfValidator.${ARG_NAME}HasNoErrorsOrWarnings COMMAND ${validate} ${ARG_FILE})
  add_test(NAME GltfBlender.${ARG_NAME}ImportsShapeKeysAndAnimation
    COMMAND sh ${VOX_GLTF_DIR}/blender_gltf_check.sh ${ARG_FILE})
  add_test(NAME GltfThreeChromium.${ARG_NAME}RendersAndAnimates
    COMMAND ${three} ${ARG_FILE} ${CMAKE_CURRENT_BINARY_DIR}/three-${ARG_NAME})
  set_tests_properties(GltfValidator.${ARG_NAME}HasNoErrorsOrWarnings
    GltfBlender.${ARG_NAME}ImportsShapeKeysAndAnimation GltfThreeChromium.${ARG_NAME}RendersAndAnimates
    PROPERTIES FIXTURES_REQUIRED ${ARG_FIXTURE} SKIP_RETURN_CODE 77 LABELS gltf TIMEOUT 120)
endfunction()

# vox_gltf_rejects(NAME <Test.Name> FIXTURE <fixture> CHECK validator|blender|three FILE <path>
#                  PATTERN <regex>): the check must fail on FILE, with a FAIL line matching PATTERN.
function(vox_gltf_rejects)
  cmake_parse_arguments(ARG "" "NAME;FIXTURE;CHECK;FILE;PATTERN" "" ${ARGN})
  if(ARG_CHECK STREQUAL "validator")
    _vox_gltf_node(command validate_gltf.mjs)
  elseif(ARG_CHECK STREQUAL "three")
    _vox_gltf_node(command three_gltf_check.mjs)
  else()
    set(command sh ${VOX_GLTF_DIR}/blender_gltf_check.sh)
  endif()
  set(extra)
  if(ARG_CHECK STREQUAL "three")
    set(extra ${CMAKE_CURRENT_BINARY_DIR}/three-${ARG_NAME})
  endif()
  add_test(NAME ${ARG_NAME}
    COMMAND sh ${VOX_GLTF_DIR}/expect_failure.sh "${ARG_PATTERN}" ${command} ${ARG_FILE} ${extra})
  set_tests_properties(${ARG_NAME} PROPERTIES
    FIXTURES_REQUIRED ${ARG_FIXTURE} SKIP_RETURN_CODE 77 LABELS gltf TIMEOUT 120)
endfunction()

# The checks themselves, on files make_test_gltf.py writes: they pass a good file, as .glb and as
# .gltf (interleaved attributes, sparse weights), and each fails on the defect it exists for.
set(fixtures ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
add_test(NAME GltfChecks.MakeTestFiles COMMAND sh -c
  "mkdir -p '${fixtures}' && for v in good bad-count dup-names over-range static; do
     '${VOX_GLTF_PYTHON3}' '${VOX_GLTF_DIR}/make_test_gltf.py' '${fixtures}/'$v.glb --variant $v || exit 1; done &&
   '${VOX_GLTF_PYTHON3}' '${VOX_GLTF_DIR}/make_test_gltf.py' '${fixtures}/good.gltf'")
set_tests_properties(GltfChecks.MakeTestFiles PROPERTIES FIXTURES_SETUP GltfTestFiles LABELS gltf)
vox_gltf_checks(NAME TestGlb FIXTURE GltfTestFiles FILE ${fixtures}/good.glb)
vox_gltf_checks(NAME TestGltf FIXTURE GltfTestFiles FILE ${fixtures}/good.gltf)
vox_gltf_rejects(NAME GltfValidator.RejectsUnequalAccessorCounts FIXTURE GltfTestFiles CHECK validator
  FILE ${fixtures}/bad-count.glb PATTERN "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT")
vox_gltf_rejects(NAME GltfBlender.RejectsTargetNamesBlenderRenames FIXTURE GltfTestFiles CHECK blender
  FILE ${fixtures}/dup-names.glb PATTERN "expected Basis then extras.targetNames")
vox_gltf_rejects(NAME GltfBlender.RejectsWeightsBlenderClamps FIXTURE GltfTestFiles CHECK blender
  FILE ${fixtures}/over-range.glb PATTERN "clamps the value to its slider range")
vox_gltf_rejects(NAME GltfThreeChromium.RejectsAnimationThatDoesNotMove FIXTURE GltfTestFiles CHECK three
  FILE ${fixtures}/static.glb PATTERN "the face does not move")

# voxface's own export: a sentence animated into head.glb and head.gltf, then every check of each.
set(export ${CMAKE_CURRENT_BINARY_DIR}/export)
add_test(NAME GltfExport.AnimateSentenceToGlbAndGltf
  COMMAND sh ${VOX_GLTF_DIR}/export_head.sh $<TARGET_FILE:voxface> ${export}/head.glb ${export}/head.gltf)
set_tests_properties(GltfExport.AnimateSentenceToGlbAndGltf PROPERTIES
  FIXTURES_SETUP GltfHeadExport LABELS gltf TIMEOUT 300)
vox_gltf_checks(NAME HeadGlb FIXTURE GltfHeadExport FILE ${export}/head.glb)
vox_gltf_checks(NAME HeadGltf FIXTURE GltfHeadExport FILE ${export}/head.gltf)
