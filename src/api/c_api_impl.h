// What the C API's handles hold and how its entry points turn exceptions into statuses; private
// to c_api.cpp and c_api_motion.cpp.
#pragma once

#include <exception>
#include <new>
#include <string>
#include <vector>

#include "voxface/voxface.h"
#include "voxface/voxface.hpp"

struct vf_model {
  voxface::Model model;
};

struct vf_animator {
  voxface::Animator animator;
};

// The arrays the accessors hand out are built once here, so their pointers stay valid for the
// motion's lifetime; the model travels along for exporters that need it (the MP4 preview).
struct vf_motion {
  voxface::Motion motion;
  voxface::Model model;
  std::string audio_path;
  std::vector<double> points, confidence, coefficients;
};

namespace voxface::capi {

// Records `message` as this thread's vf_last_error() and returns `status`.
vf_status Fail(vf_status status, std::string message);

// A NULL where an object is required: one message naming the function and the argument.
struct InvalidArgument {
  std::string message;
};

inline void Require(const void* p, const char* function, const char* argument) {
  if (p == nullptr) throw InvalidArgument{std::string(function) + ": " + argument + " is NULL"};
}

template <typename Body>
vf_status Call(Body&& body) {
  try {
    body();
    return VF_OK;
  } catch (const InvalidArgument& e) {
    return Fail(VF_INVALID_ARGUMENT, e.message);
  } catch (const UsageError& e) {
    // An option out of range that the library's own check caught (voxface.hpp UsageError).
    return Fail(VF_INVALID_ARGUMENT, e.what());
  } catch (const std::bad_alloc&) {
    return Fail(VF_ERROR, "out of memory");
  } catch (const std::exception& e) {
    return Fail(VF_ERROR, e.what());
  } catch (...) {
    return Fail(VF_ERROR, "unknown error");
  }
}

// For accessors that return a value rather than a status: `fallback` on failure.
template <typename T, typename Body>
T Get(T fallback, Body&& body) {
  T result = fallback;
  if (Call([&] { result = body(); }) != VF_OK) return fallback;
  return result;
}

}  // namespace voxface::capi
