// The C API's motion accessors (include/voxface/voxface.h): counts, the arrays built once in
// vf_motion, saving through the exporter registry.
#include "api/c_api_impl.h"

namespace {

using namespace voxface::capi;

void CheckFrame(const vf_motion* motion, int frame, const char* function) {
  if (frame < 0 || frame >= motion->motion.frames())
    throw InvalidArgument{std::string(function) + ": frame " + std::to_string(frame) + " is outside 0.." +
                          std::to_string(motion->motion.frames() - 1)};
}

}  // namespace

extern "C" {

int vf_motion_frames(const vf_motion* motion) {
  return Get(-1, [&] {
    Require(motion, "vf_motion_frames", "motion");
    return motion->motion.frames();
  });
}

int vf_motion_point_count(const vf_motion* motion) {
  return Get(-1, [&] {
    Require(motion, "vf_motion_point_count", "motion");
    return motion->motion.point_count();
  });
}

const char* vf_motion_point_name(const vf_motion* motion, int i) {
  return Get<const char*>(nullptr, [&] {
    Require(motion, "vf_motion_point_name", "motion");
    if (i < 0 || i >= motion->motion.point_count())
      throw InvalidArgument{"vf_motion_point_name: point " + std::to_string(i) + " is outside 0.." +
                            std::to_string(motion->motion.point_count() - 1)};
    return motion->motion.point_names()[static_cast<size_t>(i)].c_str();
  });
}

vf_status vf_motion_fps(const vf_motion* motion, int64_t* num, int64_t* den) {
  return Call([&] {
    Require(motion, "vf_motion_fps", "motion");
    Require(num, "vf_motion_fps", "num");
    Require(den, "vf_motion_fps", "den");
    *num = motion->motion.fps().num;
    *den = motion->motion.fps().den;
  });
}

vf_status vf_motion_time(const vf_motion* motion, int frame, double* seconds) {
  return Call([&] {
    Require(motion, "vf_motion_time", "motion");
    Require(seconds, "vf_motion_time", "seconds");
    CheckFrame(motion, frame, "vf_motion_time");
    *seconds = motion->motion.time(frame);
  });
}

// The array accessors return NULL for a NULL motion (with the message) and for an empty array.
const double* vf_motion_points(const vf_motion* motion) {
  return Get<const double*>(nullptr, [&] {
    Require(motion, "vf_motion_points", "motion");
    return motion->points.empty() ? nullptr : motion->points.data();
  });
}

const int* vf_motion_states(const vf_motion* motion) {
  return Get<const int*>(nullptr, [&] {
    Require(motion, "vf_motion_states", "motion");
    return motion->motion.states().empty() ? nullptr : motion->motion.states().data();
  });
}

const double* vf_motion_confidence(const vf_motion* motion) {
  return Get<const double*>(nullptr, [&] {
    Require(motion, "vf_motion_confidence", "motion");
    return motion->confidence.empty() ? nullptr : motion->confidence.data();
  });
}

int vf_motion_components(const vf_motion* motion) {
  return Get(-1, [&] {
    Require(motion, "vf_motion_components", "motion");
    return motion->motion.components();
  });
}

const double* vf_motion_coefficients(const vf_motion* motion) {
  return Get<const double*>(nullptr, [&] {
    Require(motion, "vf_motion_coefficients", "motion");
    return motion->coefficients.empty() ? nullptr : motion->coefficients.data();
  });
}

vf_status vf_motion_save(const vf_motion* motion, const char* path) {
  return Call([&] {
    Require(motion, "vf_motion_save", "motion");
    Require(path, "vf_motion_save", "path");
    voxface::ExportContext context;
    context.model = &motion->model;
    context.audio_path = motion->audio_path;
    voxface::Export(motion->motion, path, context);
  });
}

void vf_motion_free(vf_motion* motion) { delete motion; }

}  // extern "C"
