#include "model/feature_transform.h"

#include <Eigen/LU>

#include "core/error.h"

namespace vox::model {

void ApplyTransform(const FeatureTransform& transform, Eigen::MatrixXd* features) {
  for (const FeatureTransform::Block& k : transform.blocks) {
    const auto n = static_cast<Eigen::Index>(k.b.size());
    if (k.first < 0 || k.first + n > features->cols())
      Fail("fMLLR: a block of columns {}-{} for {} feature columns", k.first, k.first + n - 1, features->cols());
    auto cols = features->middleCols(k.first, n);
    const Eigen::MatrixXd moved = (cols * k.A.transpose()).rowwise() + k.b.transpose();
    cols = moved;
  }
}

nlohmann::json ToJson(const FeatureTransform& transform) {
  nlohmann::json blocks = nlohmann::json::array();
  for (const FeatureTransform::Block& k : transform.blocks) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < k.A.rows(); ++i) {
      std::vector<double> row(static_cast<std::size_t>(k.A.cols()));
      for (Eigen::Index j = 0; j < k.A.cols(); ++j) row[static_cast<std::size_t>(j)] = k.A(i, j);
      rows.push_back(row);
    }
    blocks.push_back({{"first", k.first}, {"A", rows}, {"b", std::vector<double>(k.b.data(), k.b.data() + k.b.size())}});
  }
  return {{"blocks", blocks}};
}

FeatureTransform TransformFromJson(const nlohmann::json& j, int acoustic_dims) {
  FeatureTransform f;
  if (!j.is_object() || !j.contains("blocks") || !j["blocks"].is_array()) Fail("fMLLR: no \"blocks\" array");
  int next = 0;
  for (const nlohmann::json& block : j["blocks"]) {
    FeatureTransform::Block k;
    if (!block.contains("first") || !block["first"].is_number_integer() || !block.contains("A") ||
        !block["A"].is_array() || !block.contains("b") || !block["b"].is_array())
      Fail("fMLLR: a block without \"first\", \"A\" and \"b\"");
    k.first = block["first"].get<int>();
    const auto n = static_cast<Eigen::Index>(block["b"].size());
    if (k.first != next || n < 1 || k.first + n > acoustic_dims)
      Fail("fMLLR: a block of columns {}-{} where {} acoustic columns follow {}", k.first, k.first + n - 1,
           acoustic_dims - next, next);
    next = static_cast<int>(k.first + n);
    if (static_cast<Eigen::Index>(block["A"].size()) != n) Fail("fMLLR: A has {} rows for {} columns", block["A"].size(), n);
    k.A.resize(n, n);
    k.b.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const nlohmann::json& row = block["A"][static_cast<std::size_t>(i)];
      if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != n) Fail("fMLLR: row {} of A is not {} numbers", i, n);
      for (Eigen::Index c = 0; c < n; ++c) {
        if (!row[static_cast<std::size_t>(c)].is_number()) Fail("fMLLR: A({}, {}) is not a number", i, c);
        k.A(i, c) = row[static_cast<std::size_t>(c)].get<double>();
      }
      if (!block["b"][static_cast<std::size_t>(i)].is_number()) Fail("fMLLR: b({}) is not a number", i);
      k.b(i) = block["b"][static_cast<std::size_t>(i)].get<double>();
    }
    if (!k.A.allFinite() || !k.b.allFinite()) Fail("fMLLR: a block holds NaN or Inf");
    if (!(k.A.determinant() > 0)) Fail("fMLLR: the block at column {} is singular or flips orientation", k.first);
    f.blocks.push_back(std::move(k));
  }
  if (next != acoustic_dims) Fail("fMLLR: the blocks cover {} of the {} acoustic columns", next, acoustic_dims);
  return f;
}

}  // namespace vox::model
