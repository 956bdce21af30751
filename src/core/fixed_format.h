// Fixed-point decimal text of a double, byte for byte what fmt's "{:.Nf}" (and printf's "%.Nf")
// writes, at a fraction of its cost: the motion's files are millions of such numbers (an hour's
// JSON holds 19 million), and fmt's exact fixed-precision path took a third of `animate -o
// x.json` on an hour. The digits come from the integer nearest x * 10^N; where that integer is
// not certain (x * 10^N within 1e-6 of a half, or too large for an exact int64), fmt writes it.
//
//   std::string s;
//   vox::AppendFixed(s, 12.3456, 3);  // "12.346", as fmt::format("{:.3f}", 12.3456)
#pragma once

#include <string>

namespace vox {

// Appends x with `decimals` digits after the point (1-9); x finite.
void AppendFixed(std::string& out, double x, int decimals);

}  // namespace vox
