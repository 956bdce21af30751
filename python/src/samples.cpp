// numpy arrays to the float samples the library takes (docs/python.md "Samples").
//   float16/32/64 (any float dtype): taken as full scale 1.0, converted to float32; a float32
//     C-contiguous array is used in place, without a copy (an hour at 48 kHz is 700 MB).
//   int16, int32: PCM, scaled by 1/32768 and 1/2^31 as libsndfile reads 16- and 32-bit WAV
//     files, so np.frombuffer(wave_bytes, np.int16) gives the same numbers as the file.
//   anything else (other ints, bool, complex, strings, objects): TypeError, because guessing
//     their scale would silently give a face that barely moves or clips.
#include <cstdint>
#include <limits>
#include <string>

#include "bindings.h"

namespace voxface::python {
namespace {

template <typename Int>
void ScaleInts(const py::array& a, double scale, std::vector<float>* out) {
  const auto c = py::array_t<Int, py::array::c_style | py::array::forcecast>::ensure(a);
  const Int* p = c.data();
  out->resize(static_cast<std::size_t>(c.size()));
  for (std::size_t i = 0; i < out->size(); ++i) (*out)[i] = static_cast<float>(p[i] * scale);
}

}  // namespace

Samples ToSamples(const py::object& object, const std::string& what) {
  if (!py::isinstance<py::array>(object))
    throw py::type_error(what + ": expected a numpy array of samples, got " +
                         std::string(py::str(py::type::of(object).attr("__name__"))));
  const auto a = py::reinterpret_borrow<py::array>(object);
  const py::dtype dt = a.dtype();
  const char kind = dt.kind();
  const std::size_t size = static_cast<std::size_t>(dt.itemsize());
  if (a.ndim() != 1 && a.ndim() != 2)
    throw py::value_error(what + ": samples must be 1-D (mono) or 2-D (frames x channels), got " +
                          std::to_string(a.ndim()) + "-D");
  Samples s;
  s.channels = a.ndim() == 2 ? static_cast<int>(a.shape(1)) : 1;
  if (a.ndim() == 2 && a.shape(1) == 0)
    throw py::value_error(what + ": a frames x channels array with 0 channels");
  if (kind == 'f') {
    auto f = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!f) throw py::error_already_set();
    s.data = f.data();
    s.count = static_cast<std::size_t>(f.size());
    s.owner = std::move(f);  // `a` itself when it was float32 and C-contiguous
    return s;
  }
  if (kind == 'i' && size == 2) {
    ScaleInts<std::int16_t>(a, 1.0 / 32768.0, &s.copy);
  } else if (kind == 'i' && size == 4) {
    ScaleInts<std::int32_t>(a, 1.0 / 2147483648.0, &s.copy);
  } else {
    throw py::type_error(what + ": samples of dtype " + std::string(py::str(static_cast<const py::object&>(dt))) +
                         " are not audio; give floats at full scale 1.0, or int16/int32 PCM");
  }
  s.data = s.copy.data();
  s.count = s.copy.size();
  return s;
}

int ToRate(const py::object& rate, const std::string& what) {
  // bool is an int in Python; True Hz is surely a mistake.
  if (!py::isinstance<py::int_>(rate) || py::isinstance<py::bool_>(rate))
    throw py::type_error(what + ": sample rate must be an int (Hz), got " +
                         std::string(py::str(py::type::of(rate).attr("__name__"))));
  long long r = 0;
  try {
    r = rate.cast<long long>();
  } catch (const py::cast_error&) {
    throw Error(what + ": sample rate " + std::string(py::str(rate)) + " Hz is not a real audio rate");
  }
  if (r < 1 || r > std::numeric_limits<int>::max())
    throw Error(what + ": sample rate " + std::to_string(r) + " Hz is not a real audio rate");
  return static_cast<int>(r);
}

}  // namespace voxface::python
