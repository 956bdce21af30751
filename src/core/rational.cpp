#include "core/rational.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.h"

namespace vox {

std::string Rational::ToString() const {
  return den == 1 ? fmt::format("{}", num) : fmt::format("{}/{}", num, den);
}

bool Rational::IsFrameRate() const {
  constexpr std::int64_t kMaxTerm = 2147483647;
  return num >= 1 && den >= 1 && num <= kMaxTerm && den <= kMaxTerm && value() <= kMaxFps;
}

Rational Rational::Parse(const std::string& text) {
  Rational r{0, 1};
  try {
    std::size_t used = 0;
    if (const auto slash = text.find('/'); slash != std::string::npos) {
      r.num = std::stoll(text.substr(0, slash), &used);
      if (used != slash) throw std::invalid_argument(text);
      r.den = std::stoll(text.substr(slash + 1), &used);
      if (used != text.size() - slash - 1) throw std::invalid_argument(text);
    } else if (text == "29.97" || text == "23.976" || text == "59.94") {
      // The NTSC rates are 1000/1001 of 30, 24 and 60; nobody means the decimal literally.
      r = {text == "29.97" ? 30000 : text == "23.976" ? 24000 : 60000, 1001};
    } else {
      const double v = std::stod(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
      r = {std::llround(v * 1000.0), 1000};
      if (std::abs(static_cast<double>(r.num) / 1000.0 - v) > 1e-9) throw std::invalid_argument(text);
    }
  } catch (const std::logic_error&) {
    FailOption("'{}' is not a frame rate (use e.g. 25, 30000/1001 or 29.97)", text);
  }
  if (r.den > 0 && r.num > 0) {
    const std::int64_t g = std::gcd(r.num, r.den);
    r = {r.num / g, r.den / g};
  }
  if (!r.IsFrameRate())
    FailOption("frame rate {} is outside (0, 1000] frames per second (or its terms exceed 2^31 - 1)", text);
  return r;
}

}  // namespace vox
