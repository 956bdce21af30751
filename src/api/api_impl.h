// What the public types hold (include/voxface/voxface.hpp), and the one place internal errors
// become voxface::Error. Private to the library.
#pragma once

#include <exception>
#include <string>
#include <vector>

#include "controls/controls.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "voxface/voxface.hpp"

namespace voxface {

struct Model::Impl {
  std::string name;
  vox::model::VoxfaceModel model;
};

struct Motion::Impl {
  vox::runtime::Animation animation;
  vox::controls::Controls controls;  // from the points (and the audio's energy), at animate time
};

namespace detail {

// Runs body(); any internal exception leaves as a voxface::Error with the same one-line,
// context-chained message the CLI prints.
template <typename Body>
auto Guard(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(vox::DescribeException(e));
  }
}

// The motion with its controls (controls/controls.h) computed for `model`.
Motion WrapMotion(vox::runtime::Animation animation, const vox::model::VoxfaceModel& model);

// The browser player page (html_exporter.cpp), registered with the runtime's formats.
std::shared_ptr<const Exporter> MakeHtmlExporter();
// The 3D head as glTF (gltf_exporter.cpp): .glb when `binary`, else .gltf.
std::shared_ptr<const Exporter> MakeGltfExporter(bool binary);

}  // namespace detail
}  // namespace voxface
