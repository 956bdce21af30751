#include "core/error.h"

namespace vox {

Error::~Error() = default;
OptionError::~OptionError() = default;
namespace {

void Append(const std::exception& e, std::string* out) {
  if (!out->empty()) *out += ": ";
  *out += e.what();
  try {
    std::rethrow_if_nested(e);
  } catch (const std::exception& inner) {
    Append(inner, out);
  } catch (...) {
    *out += ": unknown error";
  }
}

}  // namespace

std::string DescribeException(const std::exception& e) {
  std::string out;
  Append(e, &out);
  return out;
}

}  // namespace vox
