#include "core/fixed_format.h"

#include <cmath>
#include <cstdint>
#include <iterator>

#include <fmt/format.h>

namespace vox {
namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

// Past this |x * 10^N| an int64 still holds it, but the product's rounding error could reach the
// units digit; far above any coordinate, weight or time the files hold.
constexpr double kExactLimit = 1e15;

void AppendUnsigned(std::string& out, std::uint64_t v) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n > 0) out += digits[--n];
}

}  // namespace

void AppendFixed(std::string& out, double x, int decimals) {
  if (decimals < 1 || decimals > 9) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", x, decimals);
    return;
  }
  const double scale = kPow10[decimals];
  const double scaled = x * scale;
  if (!(std::fabs(scaled) < kExactLimit)) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", x, decimals);
    return;
  }
  const double nearest = std::nearbyint(scaled);
  // x * 10^N - nearest, exactly up to one rounding (the product is exact inside the FMA): the
  // rounding is certain unless the true value is within a hair of a half.
  const double rest = std::fma(x, scale, -nearest);
  if (!(std::fabs(rest) < 0.5 - 1e-6)) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", x, decimals);
    return;
  }
  // fmt writes the sign of every negative value, a -0.0 and a value that rounds to 0 included.
  if (std::signbit(x)) out += '-';
  const auto n = static_cast<std::uint64_t>(std::fabs(nearest));
  const auto unit = static_cast<std::uint64_t>(scale);
  AppendUnsigned(out, n / unit);
  out += '.';
  std::uint64_t frac = n % unit;
  char digits[9];
  for (int i = decimals - 1; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + frac % 10);
    frac /= 10;
  }
  out.append(digits, static_cast<std::size_t>(decimals));
}

}  // namespace vox
