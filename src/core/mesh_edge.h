// One mesh edge type for every stage: the tracker's springs, the model's mesh, overlays and
// warps all join two 0-based point indices (glossary.h), smaller first where built by us.
#pragma once

#include <compare>

namespace vox {

struct MeshEdge {
  int a = 0;
  int b = 0;
  friend auto operator<=>(const MeshEdge&, const MeshEdge&) = default;
};

}  // namespace vox
