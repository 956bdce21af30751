// The iBUG-68 table: unique stable names, the template's names where the points coincide, a
// connected mesh, head-stable points that exist in both point sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "track/face_template.h"
#include "track/ibug68.h"

namespace vox::track {
namespace {

TEST(Ibug68, SixtyEightUniqueNamesInIbugOrder) {
  const auto& names = ibug68::Names();
  ASSERT_EQ(static_cast<int>(names.size()), ibug68::kPoints);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names[ibug68::kEyeLeftOuter], "eye_l_outer");
  EXPECT_EQ(names[ibug68::kEyeRightOuter], "eye_r_outer");
  EXPECT_EQ(names[ibug68::kNoseTip], "nose_tip");
  EXPECT_EQ(names[ibug68::kChin], "chin");
  EXPECT_EQ(names[ibug68::kInnerUpperMid], ibug68::kInnerUpperName);
  EXPECT_EQ(names[ibug68::kInnerLowerMid], ibug68::kInnerLowerName);
  EXPECT_TRUE(ibug68::IsIbug68(names));
  EXPECT_FALSE(ibug68::IsIbug68({"eye_l_outer"}));
}

TEST(Ibug68, SharesTheTemplateNamesExceptTheCheeks) {
  // 24 of the 26 template points are iBUG points; the template's cheeks (mid-face, off the
  // contour) have no iBUG counterpart.
  const auto& names = ibug68::Names();
  int shared = 0;
  for (const TemplatePoint& p : DefaultFaceTemplate().points) {
    const bool found = std::find(names.begin(), names.end(), p.name) != names.end();
    EXPECT_EQ(found, p.name.rfind("cheek", 0) != 0) << p.name;
    shared += found;
  }
  EXPECT_EQ(shared, 24);
}

TEST(Ibug68, StablePointsAreTheTemplatesStableSet) {
  std::set<std::string> ours, templ;
  for (int k : ibug68::StableIndices()) ours.insert(ibug68::Names()[k]);
  for (const TemplatePoint& p : DefaultFaceTemplate().points)
    if (p.stable) templ.insert(p.name);
  EXPECT_EQ(ours, templ);
  for (int k : ibug68::StableIndices()) EXPECT_EQ(ibug68::GroupOf(k), ibug68::kSkull);
}

TEST(Ibug68, MeshIsOneConnectedSimpleGraph) {
  const auto& edges = ibug68::Edges();
  std::set<MeshEdge> seen;
  std::vector<int> parent(ibug68::kPoints);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (const auto& [a, b] : edges) {
    EXPECT_LT(a, b);
    EXPECT_GE(a, 0);
    EXPECT_LT(b, ibug68::kPoints);
    EXPECT_TRUE(seen.insert({a, b}).second) << "duplicate edge " << a << "-" << b;
    parent[root(a)] = root(b);
  }
  for (int k = 0; k < ibug68::kPoints; ++k) EXPECT_EQ(root(k), root(0)) << "point " << k << " not connected";
  // Both lip contours are closed rings.
  EXPECT_TRUE(seen.count({48, 59}) && seen.count({60, 67}));
}

TEST(Ibug68, TemplateCarriesNamesStableFlagsAndEdges) {
  const FaceTemplate t = ibug68::Template();
  ASSERT_EQ(t.size(), ibug68::kPoints);
  const std::vector<int> got = t.StableIndices();
  EXPECT_EQ(std::set<int>(got.begin(), got.end()),
            std::set<int>(ibug68::StableIndices().begin(), ibug68::StableIndices().end()));
  EXPECT_EQ(t.edges, ibug68::Edges());
  EXPECT_EQ(t.Find("lip_inner_lower_mid"), ibug68::kInnerLowerMid);
}

}  // namespace
}  // namespace vox::track
