// libvoxface's internal interface: what the public types hold (include/voxface/voxface.hpp) and
// the one place internal errors become voxface::Error. libvoxface_train (src/api_train/) is
// built against it and calls the runtime stages' vox:: functions in libvoxface, which exports
// them under its private version node (src/api/libvoxface.map): one copy of each in a process.
// Nothing here is installed, and it carries no compatibility promise beyond one build.
#pragma once

#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "controls/controls.h"
#include "core/error.h"
#include "core/progress.h"
#include "export/format.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"
#include "runtime/stream.h"
#include "voxface/voxface.hpp"

namespace voxface {

struct Model::Impl {
  std::string name;
  vox::model::VoxfaceModel model;
};

// The motion, and its controls computed when first asked for: by an accessor (all of them) or by
// an exporter (the groups its format reads, export/format.h Needs), once each, shared by every
// exporter the same motion goes to. A group once computed is never written again, so references
// to it stay valid while other groups are filled in; copies take what is computed so far.
struct Motion::Impl {
  vox::runtime::Animation animation;
  std::optional<Model> model;  // the controls' calibration; none: a default-constructed Motion

  Impl() = default;
  Impl(vox::runtime::Animation a, Model m) : animation(std::move(a)), model(std::move(m)) {}
  Impl(const Impl& other);
  Impl& operator=(const Impl& other);
  // The controls with at least `parts` (controls::ControlPart bits) computed. Thread-safe.
  const vox::controls::Controls& Controls(unsigned parts) const;

 private:
  mutable std::mutex mutex_;
  mutable vox::controls::Controls controls_;
  mutable unsigned computed_ = 0;
};

// Held by voxface::Animator and shared with the streams it starts (src/api/animator.cpp).
struct Animator::Impl {
  Model model;
  AnimateOptions options;
  vox::runtime::Animator animator;
  Impl(const Model& m, const AnimateOptions& o);
  Motion Animate(const float* samples, std::size_t count, int rate, int channels, const std::string& name) const;
  // The animator streams run on (runtime::StreamingAnimator), made on the first Start.
  const vox::runtime::Animator& Streaming() const;

 private:
  mutable std::once_flag streaming_once_;
  mutable std::optional<vox::runtime::Animator> streaming_;
};

namespace detail {

// The public options as the runtime's.
vox::runtime::AnimateOptions Internal(const AnimateOptions& options);

// Runs body(); any internal exception leaves as a voxface::Error with the same one-line,
// context-chained message the CLI prints.
template <typename Body>
auto Guard(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const Error&) {
    throw;
  } catch (const vox::OptionError& e) {
    throw UsageError(vox::DescribeException(e));
  } catch (const std::exception& e) {
    throw Error(vox::DescribeException(e));
  }
}

// The motion of `model`, its controls (controls/controls.h) computed when first asked for.
Motion WrapMotion(vox::runtime::Animation animation, const Model& model);

// The export request's model, audio path, settings and progress from a context (its animation
// and controls left to the caller); and the export stage's format behind a built-in exporter,
// null for an application's (src/api/exporters.cpp).
vox::exporting::ExportRequest ContextRequest(const ExportContext& context);
std::shared_ptr<const vox::exporting::Format> BuiltinFormat(const Exporter& exporter);

// The public callback as the stages' reporter (one that reports nothing for an empty callback).
// Inline: libvoxface_train needs it too, and src/api's own functions are not exported to it.
inline vox::ProgressReporter Reporter(const ProgressCallback& callback) {
  if (!callback) return {};
  return vox::ProgressReporter([callback](std::string_view stage, std::string_view unit, int64_t done, int64_t total) {
    callback(Progress{std::string(stage), std::string(unit), done, total});
  });
}

}  // namespace detail
}  // namespace voxface
