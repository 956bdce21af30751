// The C API (include/voxface/voxface.h) over the C++ one: errors, logging, models and animating
// (the motion's accessors are in c_api_motion.cpp). Every entry point catches everything: an
// exception crossing an extern "C" frame is undefined behaviour for a C caller, so each failure
// becomes a status plus a thread-local message instead.
#include <cstddef>

#include "api/c_api_impl.h"

namespace voxface::capi {
namespace {
thread_local std::string last_error;
}  // namespace

vf_status Fail(vf_status status, std::string message) {
  // Assigning may itself throw bad_alloc; the status still gets through.
  try {
    last_error = std::move(message);
  } catch (...) {
  }
  return status;
}

}  // namespace voxface::capi

namespace {

using namespace voxface::capi;

// The three fields of version 0.1; a later version reads its new fields only when o->size
// covers them, so programs built against this header keep working.
constexpr size_t kOptionsSize01 = offsetof(vf_animate_options, gain) + sizeof(double);

voxface::AnimateOptions Options(const vf_animate_options* o, const char* function) {
  voxface::AnimateOptions r;
  if (o == nullptr) return r;
  if (o->size < kOptionsSize01)
    throw InvalidArgument{std::string(function) + ": options.size " + std::to_string(o->size) +
                          " is too small (fill the options with vf_animate_options_init)"};
  r.soft = o->soft != 0;
  r.velocity_weight = o->velocity_weight;
  r.gain = o->gain;
  if (o->size >= offsetof(vf_animate_options, adapt) + sizeof(int)) {
    r.warp = o->warp;
    r.adapt = o->adapt != 0;
  }
  if (o->size >= offsetof(vf_animate_options, phonetic) + sizeof(int)) r.phonetic = o->phonetic != 0;
  if (o->size >= offsetof(vf_animate_options, transcript) + sizeof(const char*) && o->transcript != nullptr)
    r.transcript = o->transcript;
  return r;
}

vf_motion* WrapMotion(voxface::Motion motion, const voxface::Model& model, std::string audio_path) {
  auto* m = new vf_motion{std::move(motion), model, std::move(audio_path), {}, {}, {}};
  m->points = m->motion.points();
  m->confidence = m->motion.confidences();
  m->coefficients = m->motion.coefficients();
  return m;
}

vf_status AnimateSamples(const vf_animator* animator, const float* samples, size_t count, int rate, int channels,
                         vf_motion** out, const char* function) {
  return Call([&] {
    Require(out, function, "out");
    *out = nullptr;
    Require(animator, function, "animator");
    if (count > 0) Require(samples, function, "samples");
    // The C++ layer rejects these too; here they are the caller's mistake, not bad audio.
    if (rate < 1) throw InvalidArgument{std::string(function) + ": sample rate " + std::to_string(rate) + " Hz is below 1"};
    if (channels < 1) throw InvalidArgument{std::string(function) + ": " + std::to_string(channels) + " channels is below 1"};
    if (count % static_cast<size_t>(channels) != 0)
      throw InvalidArgument{std::string(function) + ": " + std::to_string(count) + " samples are not a whole number of " +
                            std::to_string(channels) + "-channel frames"};
    voxface::Motion motion = animator->animator.Animate(samples, count, rate, channels);
    *out = WrapMotion(std::move(motion), animator->animator.model(), "");
  });
}

vf_status AnimateFile(const vf_animator* animator, const char* path, vf_motion** out, const char* function,
                      vf_progress_callback progress = nullptr, void* user_data = nullptr) {
  return Call([&] {
    Require(out, function, "out");
    *out = nullptr;
    Require(animator, function, "animator");
    Require(path, function, "path");
    voxface::Motion motion =
        progress == nullptr
            ? animator->animator.AnimateFile(path)
            : animator->animator.AnimateFile(path, [&](const voxface::Progress& p) {
                // A C callback cannot throw; its non-zero answer becomes the exception that
                // abandons the call (the library leaves nothing half-done).
                if (progress(p.stage.c_str(), p.unit.c_str(), p.done, p.total, user_data) != 0)
                  throw voxface::Error(std::string(path) + ": stopped by the progress callback");
              });
    *out = WrapMotion(std::move(motion), animator->animator.model(), path);
  });
}

vf_status NewAnimator(const vf_model* model, const vf_animate_options* options, vf_animator** out,
                      const char* function) {
  return Call([&] {
    Require(out, function, "out");
    *out = nullptr;
    Require(model, function, "model");
    const voxface::AnimateOptions internal = Options(options, function);
    if (options != nullptr && !(options->gain > 0.0 && options->gain <= 10.0))
      throw InvalidArgument{std::string(function) + ": gain " + std::to_string(options->gain) + " is outside (0, 10]"};
    // The ranges of voxface::AnimateOptions (runtime/animate.h, synth/trajectory_solver.cpp).
    if (options != nullptr && !(options->velocity_weight > 0.0 && options->velocity_weight <= 1e3))
      throw InvalidArgument{std::string(function) + ": velocity_weight " + std::to_string(options->velocity_weight) +
                            " is outside (0, 1000]"};
    if (!(internal.warp >= 0.8 && internal.warp <= 1.25))
      throw InvalidArgument{std::string(function) + ": warp " + std::to_string(internal.warp) + " is outside [0.8, 1.25]"};
    *out = new vf_animator{voxface::Animator(model->model, internal)};
  });
}

}  // namespace

extern "C" {

const char* vf_version(void) {
  static const std::string version = voxface::Version();
  return version.c_str();
}

const char* vf_last_error(void) { return voxface::capi::last_error.c_str(); }

void vf_set_log_callback(vf_log_callback callback, void* user) {
  Call([&] {
    if (callback == nullptr) return voxface::SetLogCallback({});
    voxface::SetLogCallback([callback, user](voxface::LogLevel level, const std::string& message) {
      callback(static_cast<int>(level), message.c_str(), user);
    });
  });
}

vf_status vf_set_log_level(int level) {
  return Call([&] {
    if (level < 0 || level > 2)
      throw InvalidArgument{"vf_set_log_level: level " + std::to_string(level) + " is outside 0..2"};
    voxface::SetLogLevel(static_cast<voxface::LogLevel>(level));
  });
}

vf_status vf_model_load(const char* path, vf_model** out) {
  return Call([&] {
    Require(out, "vf_model_load", "out");
    *out = nullptr;
    Require(path, "vf_model_load", "path");
    *out = new vf_model{voxface::Model::Load(path)};
  });
}

vf_status vf_model_load_default(vf_model** out) {
  return Call([&] {
    Require(out, "vf_model_load_default", "out");
    *out = nullptr;
    *out = new vf_model{voxface::Model::Default()};
  });
}

vf_status vf_model_adapt(const vf_model* model, const char* const* paths, size_t count, vf_model** out) {
  return Call([&] {
    Require(out, "vf_model_adapt", "out");
    *out = nullptr;
    Require(model, "vf_model_adapt", "model");
    Require(paths, "vf_model_adapt", "paths");
    if (count == 0) throw InvalidArgument{"vf_model_adapt: count is 0 (give at least one recording)"};
    std::vector<std::string> list;
    for (size_t i = 0; i < count; ++i) {
      Require(paths[i], "vf_model_adapt", "paths[i]");
      list.emplace_back(paths[i]);
    }
    *out = new vf_model{model->model.AdaptedTo(list)};
  });
}

double vf_model_warp(const vf_model* model) {
  double w = -1;
  Call([&] {
    Require(model, "vf_model_warp", "model");
    w = model->model.warp();
  });
  return w;
}

vf_status vf_model_from_bytes(const void* data, size_t size, const char* name, vf_model** out) {
  return Call([&] {
    Require(out, "vf_model_from_bytes", "out");
    *out = nullptr;
    Require(data, "vf_model_from_bytes", "data");
    *out = new vf_model{voxface::Model::FromBytes(data, size, name != nullptr ? name : "<memory>")};
  });
}

void vf_model_free(vf_model* model) { delete model; }

const char* vf_model_name(const vf_model* model) {
  return Get<const char*>(nullptr, [&] {
    Require(model, "vf_model_name", "model");
    return model->model.name().c_str();
  });
}

vf_status vf_model_fps(const vf_model* model, int64_t* num, int64_t* den) {
  return Call([&] {
    Require(model, "vf_model_fps", "model");
    Require(num, "vf_model_fps", "num");
    Require(den, "vf_model_fps", "den");
    *num = model->model.fps().num;
    *den = model->model.fps().den;
  });
}

int vf_model_point_count(const vf_model* model) {
  return Get(-1, [&] {
    Require(model, "vf_model_point_count", "model");
    return static_cast<int>(model->model.point_names().size());
  });
}

const char* vf_model_point_name(const vf_model* model, int i) {
  return Get<const char*>(nullptr, [&] {
    Require(model, "vf_model_point_name", "model");
    const auto& names = model->model.point_names();
    if (i < 0 || static_cast<size_t>(i) >= names.size())
      throw InvalidArgument{"vf_model_point_name: point " + std::to_string(i) + " is outside 0.." +
                            std::to_string(static_cast<int>(names.size()) - 1)};
    return names[static_cast<size_t>(i)].c_str();
  });
}

int vf_model_components(const vf_model* model) {
  return Get(-1, [&] {
    Require(model, "vf_model_components", "model");
    return model->model.components();
  });
}

int vf_model_states(const vf_model* model) {
  return Get(-1, [&] {
    Require(model, "vf_model_states", "model");
    return model->model.states();
  });
}

void vf_animate_options_init(vf_animate_options* options) {
  if (options == nullptr) return;
  const voxface::AnimateOptions d;
  options->size = sizeof(vf_animate_options);
  options->soft = d.soft ? 1 : 0;
  options->velocity_weight = d.velocity_weight;
  options->gain = d.gain;
  options->warp = d.warp;
  options->adapt = d.adapt ? 1 : 0;
  options->phonetic = d.phonetic ? 1 : 0;
  options->transcript = nullptr;
}

vf_status vf_animator_new(const vf_model* model, const vf_animate_options* options, vf_animator** out) {
  return NewAnimator(model, options, out, "vf_animator_new");
}

void vf_animator_free(vf_animator* animator) { delete animator; }

vf_status vf_animator_animate_file(const vf_animator* animator, const char* path, vf_motion** out) {
  return AnimateFile(animator, path, out, "vf_animator_animate_file");
}

vf_status vf_animator_animate_file_progress(const vf_animator* animator, const char* path,
                                            vf_progress_callback progress, void* user_data, vf_motion** out) {
  return AnimateFile(animator, path, out, "vf_animator_animate_file_progress", progress, user_data);
}

vf_status vf_animator_animate_samples(const vf_animator* animator, const float* samples, size_t count, int rate,
                                      int channels, vf_motion** out) {
  return AnimateSamples(animator, samples, count, rate, channels, out, "vf_animator_animate_samples");
}

vf_status vf_animate_file(const vf_model* model, const char* path, const vf_animate_options* options,
                          vf_motion** out) {
  vf_animator* animator = nullptr;
  if (out != nullptr) *out = nullptr;
  vf_status status = NewAnimator(model, options, &animator, "vf_animate_file");
  if (status == VF_OK) status = AnimateFile(animator, path, out, "vf_animate_file");
  vf_animator_free(animator);
  return status;
}

vf_status vf_animate_samples(const vf_model* model, const float* samples, size_t count, int rate, int channels,
                             const vf_animate_options* options, vf_motion** out) {
  vf_animator* animator = nullptr;
  if (out != nullptr) *out = nullptr;
  vf_status status = NewAnimator(model, options, &animator, "vf_animate_samples");
  if (status == VF_OK) status = AnimateSamples(animator, samples, count, rate, channels, out, "vf_animate_samples");
  vf_animator_free(animator);
  return status;
}

}  // extern "C"
