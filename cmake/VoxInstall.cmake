# `cmake --install build --prefix P`: the four shared libraries, the CLI, the public headers, the
# default model with its credit, and what lets other builds find libvoxface: a CMake package
# (find_package(voxface) -> voxface::voxface, voxface::train for the training API and
# voxface::live for live.hpp, voxface::cluster for cluster.hpp) and a
# pkg-config file (voxface.pc).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VOX_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/voxface)

# The runtime's stage objects and packages are PRIVATE: an installed libvoxface.so carries its
# own NEEDED entries, so the package exports only the library and its include directory.
set_target_properties(voxface_runtime PROPERTIES EXPORT_NAME voxface)
# voxface.hpp needs no more than C++17 from its users (the library itself is built as C++20).
target_compile_features(voxface_runtime INTERFACE cxx_std_17)
# libvoxface_train finds libvoxface beside itself wherever the prefix is copied.
set_target_properties(voxface_train PROPERTIES INSTALL_RPATH "$ORIGIN" EXPORT_NAME train)
target_compile_features(voxface_train INTERFACE cxx_std_17)

install(TARGETS voxface_runtime EXPORT voxfaceTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# libvoxface_cluster (cluster.hpp: MPI ranks and batch jobs), which libvoxface_train links.
set_target_properties(voxface_cluster PROPERTIES INSTALL_RPATH "$ORIGIN" EXPORT_NAME cluster)
target_compile_features(voxface_cluster INTERFACE cxx_std_17)
install(TARGETS voxface_cluster EXPORT voxfaceTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS voxface_train EXPORT voxfaceTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# libvoxface_live (live.hpp: inputs, JSON lines, VMC OSC, the live page's server), beside them.
set_target_properties(voxface_live PROPERTIES INSTALL_RPATH "$ORIGIN" EXPORT_NAME live)
target_compile_features(voxface_live INTERFACE cxx_std_17)
install(TARGETS voxface_live EXPORT voxfaceTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS voxface RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES
  ${PROJECT_SOURCE_DIR}/include/voxface/voxface.hpp
  ${PROJECT_SOURCE_DIR}/include/voxface/voxface.h
  ${PROJECT_SOURCE_DIR}/include/voxface/export.h
  ${PROJECT_SOURCE_DIR}/include/voxface/features.hpp
  ${PROJECT_SOURCE_DIR}/include/voxface/lipsync.hpp
  ${PROJECT_SOURCE_DIR}/include/voxface/train.hpp
  ${PROJECT_SOURCE_DIR}/include/voxface/live.hpp
  ${PROJECT_SOURCE_DIR}/include/voxface/cluster.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/voxface)
# The embedded model's file too (for `voxface animate --model`, inspection, retraining), with the
# licence notice and credit that must travel with it (CC BY 4.0).
install(FILES ${PROJECT_SOURCE_DIR}/models/default.vxf ${PROJECT_SOURCE_DIR}/models/ATTRIBUTION.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/voxface)

install(EXPORT voxfaceTargets NAMESPACE voxface:: FILE voxfaceTargets.cmake DESTINATION ${VOX_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/voxfaceConfig.cmake.in
  ${PROJECT_BINARY_DIR}/voxfaceConfig.cmake INSTALL_DESTINATION ${VOX_INSTALL_CMAKEDIR})
# 0.x: a new minor version may break the API, so only the same MAJOR.MINOR satisfies a request.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/voxfaceConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/voxfaceConfig.cmake ${PROJECT_BINARY_DIR}/voxfaceConfigVersion.cmake
  DESTINATION ${VOX_INSTALL_CMAKEDIR})

# pkg-config: the prefix is found from the .pc file's own place, so a copied prefix still works.
file(RELATIVE_PATH VOX_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" VOX_PC_TO_PREFIX "${VOX_PC_TO_PREFIX}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/voxface.pc.in ${PROJECT_BINARY_DIR}/voxface.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/voxface.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
