#include "model/face_space_io.h"

#include <vector>

#include "core/error.h"

namespace vox::model {

void PutFaceSpace(ModelWriter& writer, const std::string& prefix, const face::FaceSpace& space) {
  const face::Pca& pca = space.pca();
  writer.PutLines(prefix + ".points", space.point_names());
  writer.Put(prefix + ".pca.mean", Eigen::MatrixXd(pca.mean()));
  writer.Put(prefix + ".pca.basis", pca.basis());
  writer.Put(prefix + ".pca.variances", Eigen::MatrixXd(pca.variances()));
  writer.Put(prefix + ".pca.total", Eigen::MatrixXd::Constant(1, 1, pca.total_variance()));
}

face::FaceSpace GetFaceSpace(const ModelReader& reader, const std::string& prefix) {
  std::vector<std::string> names = reader.GetLines(prefix + ".points");
  const Eigen::MatrixXd mean = reader.GetMatrix(prefix + ".pca.mean");
  const Eigen::MatrixXd variances = reader.GetMatrix(prefix + ".pca.variances");
  const Eigen::MatrixXd total = reader.GetMatrix(prefix + ".pca.total");
  if (mean.rows() != 1 || variances.cols() != 1 || total.size() != 1)
    Fail("{}: face space '{}' sections have the wrong shapes (mean {} x {}, variances {} x {})",
         reader.source(), prefix, mean.rows(), mean.cols(), variances.rows(), variances.cols());
  return WithContext(reader.source() + ": face space '" + prefix + "'", [&] {
    face::Pca pca = face::Pca::FromParts(mean.row(0), reader.GetMatrix(prefix + ".pca.basis"),
                                         variances.col(0), total(0, 0));
    return face::FaceSpace::FromParts(std::move(names), std::move(pca));
  });
}

}  // namespace vox::model
