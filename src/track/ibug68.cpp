// The iBUG 68-point table: names, head-stable points, mesh edges.
#include "track/ibug68.h"

#include <algorithm>

#include "core/error.h"
#include "face/ibug68_names.h"

namespace vox::track::ibug68 {

const std::vector<std::string>& Names() { return face::Ibug68Names(); }

const std::vector<int>& StableIndices() {
  static const std::vector<int> stable = {
      kEyeLeftOuter, kEyeLeftInner, kEyeRightInner, kEyeRightOuter, kNoseTip, 32, 34};
  return stable;
}

namespace {

// push_back with braces, not emplace_back(a, b): clang 14 (the fuzz build) has no
// parenthesised aggregate initialisation.
void Chain(int first, int last, bool closed, std::vector<MeshEdge>* e) {
  for (int i = first; i < last; ++i) e->push_back({i, i + 1});
  if (closed) e->push_back({first, last});
}

std::vector<MeshEdge> MakeEdges() {
  std::vector<MeshEdge> e;
  Chain(0, 16, false, &e);   // contour
  Chain(17, 21, false, &e);  // left brow
  Chain(22, 26, false, &e);  // right brow
  Chain(27, 30, false, &e);  // nose bridge
  Chain(31, 35, false, &e);  // nose base
  Chain(36, 41, true, &e);   // left eye
  Chain(42, 47, true, &e);   // right eye
  Chain(48, 59, true, &e);   // outer lips
  Chain(60, 67, true, &e);   // inner lips
  const MeshEdge links[] = {
      {17, 36}, {19, 37}, {21, 39}, {21, 22}, {22, 42}, {24, 44}, {26, 45},            // brows - eyes
      {39, 27}, {42, 27}, {39, 42}, {30, 33}, {31, 30}, {35, 30},                      // eyes - nose
      {0, 36},  {16, 45}, {2, 31},  {14, 35},                                          // contour - face
      {31, 48}, {33, 51}, {35, 54}, {32, 50}, {34, 52},                                // nose - upper lip
      {48, 60}, {54, 64}, {51, 62}, {57, 66}, {50, 61}, {52, 63}, {56, 65}, {58, 67},  // lips
      {4, 48},  {12, 54}, {6, 59},  {10, 55}, {8, 57}};                                // jaw - mouth
  for (const auto& l : links) e.push_back(l);
  for (auto& [a, b] : e)
    if (a > b) std::swap(a, b);
  return e;
}

}  // namespace

const std::vector<MeshEdge>& Edges() {
  static const std::vector<MeshEdge> edges = MakeEdges();
  return edges;
}

Group GroupOf(int k) {
  VOX_ASSERT(k >= 0 && k < kPoints);
  const std::vector<int>& stable = StableIndices();
  if (std::find(stable.begin(), stable.end(), k) != stable.end()) return kSkull;
  if (k <= 16) return kContour;
  if (k <= 26) return kBrows;
  if (k <= 35) return kNose;
  if (k <= 47) return kEyelids;
  if (k <= 59) return kOuterLips;
  return kInnerLips;
}

std::vector<int> Groups() {
  std::vector<int> g(kPoints);
  for (int k = 0; k < kPoints; ++k) g[k] = GroupOf(k);
  return g;
}

FaceTemplate Template() {
  FaceTemplate t;
  const std::vector<int>& stable = StableIndices();
  for (int k = 0; k < kPoints; ++k)
    t.points.push_back({Names()[k], 0.0, 0.0, std::find(stable.begin(), stable.end(), k) != stable.end()});
  t.edges = Edges();
  return t;
}

bool IsIbug68(const std::vector<std::string>& names) { return names == Names(); }

}  // namespace vox::track::ibug68
