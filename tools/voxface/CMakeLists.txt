# The voxface CLI: main.cpp plus one file per subcommand, each a thin shell over the libraries.
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(voxface ${srcs})
# The CLI is the public API's first user: animate and features of libvoxface (voxface.hpp,
# features.hpp), the training commands of libvoxface_train (train.hpp). It sees no internal
# header. The default model is the one embedded in libvoxface.
target_link_libraries(voxface PRIVATE voxface_train voxface_live voxface_cluster voxface_runtime CLI11::CLI11 fmt::fmt)
# Found next to the binary after installation ($ORIGIN/../lib) and in the build tree.
set_target_properties(voxface PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
# Each subcommand's file registers it through a Setup and a kRegistrar of its own, file-local
# inside a namespace named after the file (vox::cli::animate_cmd), so that the unity build can
# compile them eight at a time: one at a time, each parsing CLI11 again, they took ~125 s of a
# core in every build.
