// Stores a trained face space (point names + PCA) in a model file and reads it back, so that
// `train` and `animate` agree on the face vectors (TR-98-20 §3: PCA-reduced point positions).
// Sections, under a caller-chosen prefix P (e.g. "face"):
//   P.points          UTF-8 string, point names joined by '\n' in template order
//   P.pca.mean        f64 matrix 1 x 2P, the mean face
//   P.pca.basis       f64 matrix 2P x K, orthonormal columns
//   P.pca.variances   f64 matrix K x 1, eigenvalues, decreasing
//   P.pca.total       f64 matrix 1 x 1, total variance of the training frames
#pragma once

#include <string>

#include "face/face_vectors.h"
#include "model/model_reader.h"
#include "model/model_writer.h"

namespace vox::model {

// Throws vox::Error if a name contains '\n' (the separator) or a section already exists.
void PutFaceSpace(ModelWriter& writer, const std::string& prefix, const face::FaceSpace& space);

// Throws vox::Error naming the file and the missing/mistyped section, or the inconsistency
// (shapes that disagree, a basis that is not orthonormal).
face::FaceSpace GetFaceSpace(const ModelReader& reader, const std::string& prefix);

}  // namespace vox::model
