// Everything `voxface animate` needs, as trained by `voxface train` (TR-98-20 §2, Figure 3): the
// face's point set and mesh, the PCA face space, the audio feature configuration, the facial HMM
// (dynamics + [position, velocity] outputs in PCA space) and the vocal HMM (the same state machine
// with audio outputs), and a reference face image with its points for rendering. Stored in the
// section container of model_file.h (format: docs/model-format.md).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/rational.h"
#include "core/mesh_edge.h"
#include "face/face_vectors.h"
#include "hmm/gaussian_hmm.h"

namespace vox::model {

struct VoxfaceModel {
  // Frame rate of the training video, which is also the rate `animate` produces (num/den).
  Rational frame_rate{25, 1};
  // Mesh edges between point indices (the tracker's springs), for overlays and warps.
  std::vector<MeshEdge> mesh_edges;
  // Point names (in order) and the PCA face space over registered coordinates (pixels).
  face::FaceSpace face_space;
  // Audio features: the options the feature pipeline was run with (JSON, written and read by the
  // audio stage) and the resulting column names, in the order of the vocal HMM's dimensions.
  nlohmann::json feature_config;
  std::vector<std::string> feature_columns;
  // Facial HMM: outputs over [PCA position, PCA velocity] (2K dims). Synthesis uses these.
  hmm::GaussianHmm facial;
  // Vocal HMM: facial.initial and facial.transition with per-state audio Gaussians.
  hmm::GaussianHmm vocal;
  // How the audio outputs were estimated: "hard" (Viterbi path, TR-98-20 §2.2) or "soft"
  // (state posteriors, Voice Puppetry).
  std::string remap = "hard";
  // A frame of the training video (PNG bytes) and its registered-frame points (P x 2, pixels in
  // that image), so renderers can warp a real face.
  std::vector<uint8_t> reference_png;
  Eigen::MatrixXd reference_points;
  // Free-form provenance: training clips, seed, estimator, diagnostics, data credit.
  nlohmann::json provenance;

  double fps() const { return frame_rate.value(); }
  // Throws vox::Error naming the first inconsistency (sizes, state counts, names).
  void Validate() const;
  // Declared here and defined in voxface_model.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  VoxfaceModel();
  VoxfaceModel(const VoxfaceModel&);
  VoxfaceModel(VoxfaceModel&&) noexcept;
  VoxfaceModel& operator=(const VoxfaceModel&);
  VoxfaceModel& operator=(VoxfaceModel&&) noexcept;
  ~VoxfaceModel();
};

// Atomic write; throws vox::Error naming the path.
void SaveModel(const VoxfaceModel& model, const std::filesystem::path& path);
// The bytes SaveModel writes.
std::string SerializeModel(const VoxfaceModel& model);
// Throws vox::Error naming the path on a missing, truncated, corrupt or other-version file.
VoxfaceModel LoadModel(const std::filesystem::path& path);
// The same from a file's bytes in memory; `source` names it in errors.
VoxfaceModel ParseModel(std::string bytes, const std::string& source);

}  // namespace vox::model
