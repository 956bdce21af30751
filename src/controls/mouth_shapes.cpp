#include "controls/mouth_shapes.h"

#include "core/error.h"

namespace vox::controls {

void MouthShapeOptions::Validate() const {
  for (double v : {voiced, closed, slightly_open, wide, puckered, pucker_open, rounded, tucked})
    if (!(v >= 0 && v <= 1)) FailOption("mouth shapes: every threshold must be in [0, 1]");
  if (!(closed < slightly_open && slightly_open < wide)) FailOption("mouth shapes: need closed < slightly_open < wide");
}

std::vector<MouthShape> ChooseMouthShapes(const MouthFeatures& m, const MouthShapeOptions& o) {
  o.Validate();
  std::vector<MouthShape> out(static_cast<std::size_t>(m.open.size()));
  for (Eigen::Index t = 0; t < m.open.size(); ++t) {
    const double open = m.open(t);
    MouthShape s;
    if (m.voiced(t) < o.voiced) {
      s = MouthShape::X;
    } else if (open < o.closed) {
      s = MouthShape::A;
    } else if (m.tuck(t) >= o.tucked && open < o.slightly_open) {
      s = MouthShape::G;
    } else if (m.round(t) >= o.puckered && open < o.pucker_open) {
      s = MouthShape::F;
    } else if (m.round(t) >= o.rounded) {
      s = MouthShape::E;
    } else if (open < o.slightly_open) {
      s = MouthShape::B;
    } else if (open < o.wide) {
      s = MouthShape::C;
    } else {
      s = MouthShape::D;
    }
    out[static_cast<std::size_t>(t)] = s;
  }
  return out;
}

}  // namespace vox::controls
