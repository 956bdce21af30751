// The iBUG -> canonical vertex table checked on the mesh itself: every group in its order,
// mirror pairs mirrored, the lip ring a closed loop of mesh edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

#include "core/error.h"
#include "face/ibug68_names.h"
#include "head/canonical_face.h"
#include "head/head_topology.h"
#include "head/landmark_vertices.h"

namespace vox::head {
namespace {

double X(int ibug) { return CanonicalFace().vertices(Ibug68Vertices()[ibug], 0); }
double Y(int ibug) { return CanonicalFace().vertices(Ibug68Vertices()[ibug], 1); }

TEST(CanonicalFace, IsMediaPipesMesh) {
  EXPECT_EQ(CanonicalFace().size(), 468);
  EXPECT_EQ(CanonicalFace().triangles.size(), 898u);
}

TEST(LandmarkVertices, SixtyEightDistinctVertices) {
  const auto v = Ibug68Vertices();
  ASSERT_EQ(v.size(), 68u);
  EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), 68u);
  for (const int i : v) EXPECT_TRUE(i >= 0 && i < CanonicalFace().size());
  EXPECT_EQ(MatchLandmarks(face::Ibug68Names()).size(), 68u);
}

TEST(LandmarkVertices, GroupsRunInIbugOrder) {
  // Canonical x grows toward the image's right (the face's left): iBUG's left-to-right order.
  // The contour: from the temples (0, 16; a little inside the cheeks' widest, 1 and 15) round
  // the chin.
  for (int i = 1; i < 15; ++i) EXPECT_LT(X(i), X(i + 1)) << "contour " << i;
  EXPECT_LT(X(0), X(2));
  EXPECT_NEAR(X(0), X(1), 0.2);
  for (int i = 0; i < 8; ++i) EXPECT_GT(Y(i), Y(i + 1) - 1e-9) << "contour down to the chin " << i;
  for (int i = 17; i < 26; ++i) EXPECT_LT(X(i), X(i + 1)) << "brows " << i;
  for (int i = 27; i < 30; ++i) EXPECT_GT(Y(i), Y(i + 1)) << "nose bridge " << i;
  for (int i = 31; i < 35; ++i) EXPECT_LT(X(i), X(i + 1)) << "nose base " << i;
  // Eyes: outer < upper lids < inner corner; lids above the corners' line, lower lids below.
  EXPECT_LT(X(36), X(37));
  EXPECT_LT(X(38), X(39));
  EXPECT_GT(Y(37), Y(41));
  EXPECT_GT(Y(44), Y(46));
  EXPECT_LT(X(39), X(42));
  // Lips: upper above lower, corners outermost, inner inside outer.
  EXPECT_GT(Y(51), Y(62));
  EXPECT_GT(Y(62), Y(66));
  EXPECT_GT(Y(66), Y(57));
  EXPECT_LT(X(48), X(60));
  EXPECT_GT(X(54), X(64));
}

TEST(LandmarkVertices, MirrorPairsMirror) {
  const int pairs[][2] = {{0, 16}, {3, 13}, {8, 8}, {17, 26}, {21, 22}, {31, 35}, {36, 45}, {39, 42},
                          {37, 44}, {41, 46}, {48, 54}, {50, 52}, {58, 56}, {60, 64}, {61, 63}, {67, 65}};
  for (const auto& p : pairs) {
    EXPECT_NEAR(X(p[0]), -X(p[1]), 1e-6) << p[0] << " / " << p[1];
    EXPECT_NEAR(Y(p[0]), Y(p[1]), 1e-6) << p[0] << " / " << p[1];
  }
}

TEST(LandmarkVertices, LipRingIsALoopOfMeshEdgesThroughTheInnerLips) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : CanonicalFace().triangles)
    for (int k = 0; k < 3; ++k) edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
  const auto ring = InnerLipRing();
  for (std::size_t k = 0; k < ring.size(); ++k)
    EXPECT_TRUE(edges.contains(std::minmax(ring[k], ring[(k + 1) % ring.size()]))) << k;
  const std::set<int> on_ring(ring.begin(), ring.end());
  for (int i = 60; i < 68; ++i) EXPECT_TRUE(on_ring.contains(Ibug68Vertices()[i])) << i;
}

// Each undirected edge of `triangles` with the number of triangles that use it.
std::map<std::pair<int, int>, int> EdgeUses(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  return uses;
}

TEST(HeadTopology, OpensTheMouthAndFindsTheForeheadEdge) {
  const FaceMesh& face = CanonicalFace();
  const HeadTopology t = OpenMouth(face);
  ASSERT_EQ(t.triangles.size(), 898u - 18u);
  // Only the canonical triangles are kept, each once, and the 18 gone are the ones with all three
  // corners on the inner lip ring.
  const auto ring = InnerLipRing();
  const std::set<int> on_ring(ring.begin(), ring.end());
  std::set<std::array<int, 3>> kept(t.triangles.begin(), t.triangles.end());
  EXPECT_EQ(kept.size(), t.triangles.size());
  for (const auto& tri : face.triangles) {
    const bool across = on_ring.contains(tri[0]) && on_ring.contains(tri[1]) && on_ring.contains(tri[2]);
    EXPECT_NE(kept.contains(tri), across) << tri[0] << " " << tri[1] << " " << tri[2];
  }
  // The mouth is now a hole: every ring edge borders one triangle, and the mesh, a disc before
  // (Euler characteristic V - E + F = 1), is an annulus (0), every vertex still in a triangle.
  const auto before = EdgeUses(face.triangles), after = EdgeUses(t.triangles);
  for (std::size_t k = 0; k < ring.size(); ++k) EXPECT_EQ(after.at(std::minmax(ring[k], ring[(k + 1) % ring.size()])), 1) << k;
  std::set<int> used;
  for (const auto& tri : t.triangles) used.insert(tri.begin(), tri.end());
  EXPECT_EQ(static_cast<int>(used.size()), face.size());
  EXPECT_EQ(face.size() - static_cast<long>(before.size()) + static_cast<long>(face.triangles.size()), 1);
  EXPECT_EQ(face.size() - static_cast<long>(after.size()) + static_cast<long>(t.triangles.size()), 0);
  // The still edge: vertices of the outer outline (edges of one triangle, off the lip ring) above
  // both temples, among them the mesh's highest vertex, and one unbroken stretch of the outline.
  ASSERT_FALSE(t.still.empty());
  Eigen::Index top = 0;
  face.vertices.col(1).maxCoeff(&top);
  const std::set<int> still(t.still.begin(), t.still.end());
  EXPECT_TRUE(still.contains(static_cast<int>(top)));
  for (const int v : t.still) {
    EXPECT_GT(face.vertices(v, 1), std::max(Y(0), Y(16))) << v;
    EXPECT_FALSE(on_ring.contains(v)) << v;
  }
  std::map<int, std::vector<int>> along;  // the outline's edges between still vertices
  for (const auto& [edge, n] : after)
    if (n == 1 && still.contains(edge.first) && still.contains(edge.second)) {
      along[edge.first].push_back(edge.second);
      along[edge.second].push_back(edge.first);
    }
  std::set<int> reached{t.still.front()};
  for (std::vector<int> todo{t.still.front()}; !todo.empty();) {
    const int v = todo.back();
    todo.pop_back();
    for (const int w : along[v])
      if (reached.insert(w).second) todo.push_back(w);
  }
  EXPECT_EQ(reached, still) << "the still vertices are not one stretch of the outline";
  FaceMesh other = CanonicalFace();
  other.triangles.resize(100);
  EXPECT_THROW(OpenMouth(other), Error);
}

TEST(ParseObj, ReadsVerticesAndFacesAndNamesBadLines) {
  const FaceMesh m = ParseObj("# c\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n", "t.obj");
  EXPECT_EQ(m.size(), 3);
  EXPECT_EQ(m.triangles[0], (std::array<int, 3>{0, 1, 2}));
  try {
    ParseObj("v 0 0 0\nf 1 2 3\n", "bad.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseObj("v 0 0 nan\n", "n.obj"), Error);
  EXPECT_THROW(ParseObj("v 0 0 0\n", "empty.obj"), Error);
}

}  // namespace
}  // namespace vox::head
