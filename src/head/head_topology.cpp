#include "head/head_topology.h"

#include <algorithm>
#include <map>
#include <unordered_set>

#include "core/error.h"
#include "head/landmark_vertices.h"

namespace vox::head {

HeadTopology OpenMouth(const FaceMesh& mesh) {
  const std::span<const int> ring = InnerLipRing();
  const std::unordered_set<int> on_ring(ring.begin(), ring.end());
  HeadTopology t;
  std::size_t dropped = 0;
  for (const auto& tri : mesh.triangles) {
    if (on_ring.contains(tri[0]) && on_ring.contains(tri[1]) && on_ring.contains(tri[2]))
      ++dropped;
    else
      t.triangles.push_back(tri);
  }
  if (dropped != ring.size() - 2)
    Fail("the face mesh is not MediaPipe's canonical mesh: {} triangles close its lips, not {}", dropped,
         ring.size() - 2);
  // The outline: edges of one triangle only.
  std::map<std::pair<int, int>, int> uses;
  for (const auto& tri : t.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(tri[k], tri[(k + 1) % 3])];
  std::unordered_set<int> outline;
  for (const auto& [edge, n] : uses)
    if (n == 1 && !on_ring.contains(edge.first)) outline.insert({edge.first, edge.second});
  const std::span<const int> ibug = Ibug68Vertices();
  const double temples = std::max(mesh.vertices(ibug[0], 1), mesh.vertices(ibug[16], 1));
  for (const int v : outline)
    if (mesh.vertices(v, 1) > temples) t.still.push_back(v);
  std::sort(t.still.begin(), t.still.end());
  return t;
}

}  // namespace vox::head
