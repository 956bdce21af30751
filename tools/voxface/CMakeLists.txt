# The voxface CLI: main.cpp plus one file per subcommand, each a thin shell over the libraries.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(voxface ${srcs})
target_link_libraries(voxface PRIVATE vox::core vox::audio vox::video vox::track vox::hmm vox::face
  vox::synth vox::model vox::render vox::eval vox::pipeline CLI11::CLI11)
target_compile_definitions(voxface PRIVATE VOX_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/default.vxf")
