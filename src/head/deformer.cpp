#include "head/deformer.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "core/error.h"

namespace vox::head {
namespace {

enum class Role { kFree, kHandle, kStill };

}  // namespace

Eigen::MatrixXd BiharmonicWeights(const Eigen::MatrixX3d& x, const std::vector<std::array<int, 3>>& triangles,
                                  std::span<const int> handles, std::span<const int> still) {
  const auto n = static_cast<int>(x.rows());
  // Cotangent Laplacian and lumped areas.
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd area = Eigen::VectorXd::Zero(n);
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
      const Eigen::Vector3d a = x.row(i) - x.row(o), b = x.row(j) - x.row(o);
      const double cross = a.cross(b).norm();
      if (cross <= 0) continue;  // a degenerate triangle adds nothing
      const double w = std::max(0.0, 0.5 * a.dot(b) / cross);
      L(i, j) -= w;
      L(j, i) -= w;
      L(i, i) += w;
      L(j, j) += w;
    }
    const double a3 = (x.row(t[1]) - x.row(t[0])).cross(x.row(t[2]) - x.row(t[0])).norm() / 6.0;
    for (const int v : t) area(v) += a3;
  }
  std::vector<Role> role(static_cast<std::size_t>(n), Role::kFree);
  for (const int h : handles) {
    if (h < 0 || h >= n || role[static_cast<std::size_t>(h)] != Role::kFree)
      Fail("deformation handle {} repeats or is out of range", h);
    role[static_cast<std::size_t>(h)] = Role::kHandle;
  }
  for (const int s : still) {
    if (s < 0 || s >= n) Fail("still vertex {} is out of range", s);
    if (role[static_cast<std::size_t>(s)] == Role::kHandle) Fail("vertex {} is both a handle and still", s);
    role[static_cast<std::size_t>(s)] = Role::kStill;
  }
  for (int v = 0; v < n; ++v) area(v) = std::max(area(v), 1e-12);
  const Eigen::MatrixXd Q = L.transpose() * area.cwiseInverse().asDiagonal() * L;
  std::vector<int> free;
  for (int v = 0; v < n; ++v)
    if (role[static_cast<std::size_t>(v)] == Role::kFree) free.push_back(v);
  const auto f = static_cast<Eigen::Index>(free.size()), h = static_cast<Eigen::Index>(handles.size());
  Eigen::MatrixXd Qff(f, f), Qfh(f, h);
  for (Eigen::Index r = 0; r < f; ++r) {
    for (Eigen::Index c = 0; c < f; ++c) Qff(r, c) = Q(free[r], free[c]);
    for (Eigen::Index c = 0; c < h; ++c) Qfh(r, c) = Q(free[r], handles[c]);
  }
  // Scale-free test of definiteness: a part with no constraint gives a (near) zero pivot.
  const Eigen::LLT<Eigen::MatrixXd> llt(Qff);
  const double scale = Qff.diagonal().cwiseAbs().maxCoeff();
  if (llt.info() != Eigen::Success || (f > 0 && llt.matrixLLT().diagonal().minCoeff() < 1e-9 * std::sqrt(scale)))
    Fail("the mesh has a part with no handle and no still vertex: its deformation is undetermined");
  const Eigen::MatrixXd Wf = llt.solve(-Qfh);
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(n, h);
  for (Eigen::Index r = 0; r < f; ++r) W.row(free[r]) = Wf.row(r);
  for (Eigen::Index c = 0; c < h; ++c) W(handles[c], c) = 1.0;
  return W;
}

}  // namespace vox::head
