// An affine map of a model's acoustic feature columns, x' = A x + b per block of columns: the
// fMLLR transform `voxface adapt` estimates (runtime/fmllr.h) and stores in the model's feature
// configuration ("fmllr"), where the model's Validate checks it on load, so a damaged one is
// reported naming the file.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace vox::model {

// One affine map per block of acoustic columns.
struct FeatureTransform {
  struct Block {
    int first = 0;          // first column
    Eigen::MatrixXd A;      // D_k x D_k
    Eigen::VectorXd b;      // D_k
  };
  std::vector<Block> blocks;
  bool empty() const { return blocks.empty(); }
};

// x' = A x + b for each block of every row. Throws vox::Error when a block reaches past the
// features' columns.
void ApplyTransform(const FeatureTransform& transform, Eigen::MatrixXd* features);

// As stored in a model's feature configuration ("fmllr"): {"blocks": [{"first", "A" (rows),
// "b"}]}, the blocks in order from column 0 and covering the `acoustic_dims` first columns (all
// but the phonetic stream's: phonetic::AcousticColumns).
// TransformFromJson throws vox::Error naming what is wrong (sizes, non-finite entries, a block
// with det A <= 0).
nlohmann::json ToJson(const FeatureTransform& transform);
FeatureTransform TransformFromJson(const nlohmann::json& j, int acoustic_dims);

}  // namespace vox::model
