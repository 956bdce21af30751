// The template: the named points, a connected mesh, sane normalised coordinates.
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "track/face_template.h"

namespace vox::track {
namespace {

TEST(FaceTemplate, HasTheRequiredNamedPoints) {
  const FaceTemplate& t = DefaultFaceTemplate();
  for (const char* n : {"eye_l_outer", "eye_l_inner", "eye_r_inner", "eye_r_outer", "nose_tip",
                        "mouth_l", "mouth_r", "lip_upper_mid", "lip_lower_mid", "chin",
                        "brow_l_inner", "brow_l_mid", "brow_l_outer", "brow_r_inner", "brow_r_mid",
                        "brow_r_outer"})
    EXPECT_GE(t.Find(n), 0) << n;
  EXPECT_EQ(t.size(), 26);
  EXPECT_EQ(t.Find("no_such_point"), -1);
  std::set<std::string> names;
  for (const auto& p : t.points) {
    names.insert(p.name);
    EXPECT_GT(p.u, 0);
    EXPECT_LT(p.u, 1);
    EXPECT_GT(p.v, 0);
    EXPECT_LT(p.v, 1);
  }
  EXPECT_EQ(names.size(), t.points.size()) << "names are unique";
  EXPECT_GE(t.StableIndices().size(), 5u) << "eye corners and nose register the head";
}

TEST(FaceTemplate, MeshIsConnectedAndSimple) {
  const FaceTemplate& t = DefaultFaceTemplate();
  EXPECT_EQ(t.edges.size(), 56u);
  std::set<std::pair<int, int>> seen;
  std::vector<std::vector<int>> adj(t.size());
  for (auto [a, b] : t.edges) {
    EXPECT_LT(a, b);
    EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate edge " << a << "-" << b;
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<bool> reached(t.size(), false);
  std::function<void(int)> visit = [&](int k) {
    if (reached[k]) return;
    reached[k] = true;
    for (int n : adj[k]) visit(n);
  };
  visit(0);
  for (int k = 0; k < t.size(); ++k) {
    EXPECT_TRUE(reached[k]) << t.points[k].name << " is not connected";
    EXPECT_GE(adj[k].size(), 2u) << t.points[k].name << " needs two springs to be held";
  }
}

TEST(FaceTemplate, PlaceScalesIntoTheBox) {
  const FaceTemplate& t = DefaultFaceTemplate();
  const auto pts = t.Place({100, 50, 200, 100});
  const int k = t.Find("nose_tip");
  EXPECT_DOUBLE_EQ(pts[k].x, 100 + 200 * t.points[k].u);
  EXPECT_DOUBLE_EQ(pts[k].y, 50 + 100 * t.points[k].v);
  EXPECT_LT(pts[t.Find("eye_l_outer")].x, pts[t.Find("eye_r_outer")].x) << "_l is image left";
  EXPECT_LT(pts[t.Find("lip_upper_mid")].y, pts[t.Find("lip_lower_mid")].y);
}

}  // namespace
}  // namespace vox::track
