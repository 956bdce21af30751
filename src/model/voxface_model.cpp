// SaveModel / LoadModel / Validate for the animate model (voxface_model.h). Sections (all under
// the container of model_file.h; the table is repeated in docs/model-format.md):
//   model.schema             i64 [1]          which set of sections this file carries (kSchema)
//   model.fps                i64 [num, den]   training video frame rate
//   mesh.edges               i64 [a0 b0 a1 b1 ...]
//   face.*                   face space (face_space_io.h)
//   audio.config             JSON             feature pipeline options
//   audio.columns            string           feature column names joined by '\n'
//   hmm.facial.* / hmm.vocal.*   initial N x 1, transition N x N, means N x D,
//                                covariances (N D) x D (state i's block is rows i D .. i D + D - 1)
//   hmm.remap                string           "hard" or "soft"
//   reference.png            bytes            PNG of a training frame (may be empty)
//   reference.points         f64 P x 2        its points (0 x 2 when there is no image)
//   provenance               JSON
#include "model/voxface_model.h"

#include "phonetic/phone_posteriors.h"
#include "model/feature_transform.h"

#include <algorithm>
#include <cstdint>
#include <set>

#include "core/error.h"
#include "model/face_space_io.h"
#include "model/model_reader.h"
#include "model/model_writer.h"

namespace vox::model {

VoxfaceModel::VoxfaceModel() = default;
VoxfaceModel::VoxfaceModel(const VoxfaceModel&) = default;
VoxfaceModel::VoxfaceModel(VoxfaceModel&&) noexcept = default;
VoxfaceModel& VoxfaceModel::operator=(const VoxfaceModel&) = default;
VoxfaceModel& VoxfaceModel::operator=(VoxfaceModel&&) noexcept = default;
VoxfaceModel::~VoxfaceModel() = default;

namespace {

// Bumped when the set or meaning of the sections above changes (the container version in
// model_file.h covers only the byte layout).
constexpr std::int64_t kSchema = 1;

// PNG signature: a reference image that does not start with it would only fail at render time.
constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};

void PutHmm(ModelWriter& w, const std::string& prefix, const hmm::GaussianHmm& m) {
  const int n = m.States(), d = m.Dims();
  Eigen::MatrixXd means(n, d), covariances(static_cast<Eigen::Index>(n) * d, d);
  for (int i = 0; i < n; ++i) {
    means.row(i) = m.outputs[static_cast<std::size_t>(i)].mean.transpose();
    covariances.middleRows(static_cast<Eigen::Index>(i) * d, d) =
        m.outputs[static_cast<std::size_t>(i)].covariance;
  }
  w.Put(prefix + ".initial", Eigen::MatrixXd(m.initial));
  w.Put(prefix + ".transition", m.transition);
  w.Put(prefix + ".means", means);
  w.Put(prefix + ".covariances", covariances);
}

hmm::GaussianHmm GetHmm(const ModelReader& r, const std::string& prefix) {
  const Eigen::MatrixXd initial = r.GetMatrix(prefix + ".initial");
  const Eigen::MatrixXd transition = r.GetMatrix(prefix + ".transition");
  const Eigen::MatrixXd means = r.GetMatrix(prefix + ".means");
  const Eigen::MatrixXd covariances = r.GetMatrix(prefix + ".covariances");
  const Eigen::Index n = initial.rows(), d = means.cols();
  if (initial.cols() != 1 || transition.rows() != n || transition.cols() != n ||
      means.rows() != n || covariances.rows() != n * d || covariances.cols() != d)
    Fail("{}: HMM '{}' sections have inconsistent shapes (initial {} x {}, transition {} x {}, "
         "means {} x {}, covariances {} x {})",
         r.source(), prefix, initial.rows(), initial.cols(), transition.rows(), transition.cols(),
         means.rows(), means.cols(), covariances.rows(), covariances.cols());
  hmm::GaussianHmm m;
  m.initial = initial.col(0);
  m.transition = transition;
  m.outputs.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    m.outputs[static_cast<std::size_t>(i)].mean = means.row(i).transpose();
    m.outputs[static_cast<std::size_t>(i)].covariance = covariances.middleRows(i * d, d);
  }
  return m;
}

void CheckHmm(const hmm::GaussianHmm& m, const std::string& what) {
  WithContext(what, [&] { m.Validate(); });
}

}  // namespace

void VoxfaceModel::Validate() const {
  if (!frame_rate.IsFrameRate())
    Fail("model frame rate {}/{} is not a frame rate (positive terms up to 2^31 - 1, at most {} fps)",
         frame_rate.num, frame_rate.den, Rational::kMaxFps);
  const int p = face_space.points();
  if (p == 0) Fail("model face space has no points");
  if (face_space.components() == 0) Fail("model face space has no PCA components");
  for (std::size_t e = 0; e < mesh_edges.size(); ++e) {
    const auto [a, b] = mesh_edges[e];
    if (a < 0 || b < 0 || a >= p || b >= p || a == b)
      Fail("model mesh edge {} ({}, {}) is not a pair of distinct points among {}", e, a, b, p);
  }
  if (!feature_config.is_object()) Fail("model feature configuration is not a JSON object");
  if (feature_columns.empty()) Fail("model has no audio feature columns");
  std::set<std::string> unique(feature_columns.begin(), feature_columns.end());
  if (unique.size() != feature_columns.size()) Fail("model audio feature columns repeat a name");
  // An adapted model's feature transform (voxface adapt): checked here, where a loaded model's
  // errors name its file, rather than first when an Animator applies it.
  if (feature_config.contains("fmllr"))
    WithContext("model feature transform", [&] {
      TransformFromJson(feature_config["fmllr"], static_cast<int>(phonetic::AcousticColumns(feature_columns)));
    });
  CheckHmm(facial, "model facial HMM");
  CheckHmm(vocal, "model vocal HMM");
  if (facial.Dims() != 2 * face_space.components())
    Fail("model facial HMM has {} dimensions, expected 2 x {} PCA components", facial.Dims(),
         face_space.components());
  if (vocal.States() != facial.States())
    Fail("model vocal HMM has {} states, the facial HMM {}", vocal.States(), facial.States());
  if (vocal.Dims() != static_cast<int>(feature_columns.size()))
    Fail("model vocal HMM has {} dimensions for {} audio feature columns", vocal.Dims(),
         feature_columns.size());
  // Figure 3: the vocal HMM reuses the facial state machine unchanged.
  if ((vocal.initial - facial.initial).cwiseAbs().maxCoeff() > 1e-12 ||
      (vocal.transition - facial.transition).cwiseAbs().maxCoeff() > 1e-12)
    Fail("model vocal HMM does not share the facial HMM's initial and transition probabilities");
  if (remap != "hard" && remap != "soft")
    Fail("model remap '{}' must be 'hard' or 'soft'", remap);
  if (reference_png.empty()) {
    if (reference_points.size() != 0)
      Fail("model has reference points but no reference image");
  } else {
    if (reference_png.size() < 8 ||
        !std::equal(std::begin(kPngSignature), std::end(kPngSignature), reference_png.begin()))
      Fail("model reference image is not a PNG");
    if (reference_points.rows() != p || reference_points.cols() != 2)
      Fail("model reference points are {} x {}, expected {} x 2", reference_points.rows(),
           reference_points.cols(), p);
    if (!reference_points.allFinite()) Fail("model reference points hold NaN or Inf");
  }
}

namespace {

ModelWriter WriteModel(const VoxfaceModel& model) {
  model.Validate();
  ModelWriter w;
  w.PutInts("model.schema", {kSchema});
  w.PutInts("model.fps", {model.frame_rate.num, model.frame_rate.den});
  std::vector<std::int64_t> edges;
  edges.reserve(model.mesh_edges.size() * 2);
  for (const auto& [a, b] : model.mesh_edges) {
    edges.push_back(a);
    edges.push_back(b);
  }
  w.PutInts("mesh.edges", edges);
  PutFaceSpace(w, "face", model.face_space);
  w.PutJson("audio.config", model.feature_config);
  w.PutLines("audio.columns", model.feature_columns);
  PutHmm(w, "hmm.facial", model.facial);
  PutHmm(w, "hmm.vocal", model.vocal);
  w.Put("hmm.remap", model.remap);
  w.PutBytes("reference.png", model.reference_png);
  Eigen::MatrixXd points = model.reference_points;
  if (points.size() == 0) points.resize(0, 2);
  w.Put("reference.points", points);
  w.PutJson("provenance", model.provenance.is_null() ? nlohmann::json::object()
                                                     : model.provenance);
  return w;
}

}  // namespace

void SaveModel(const VoxfaceModel& model, const std::filesystem::path& path) {
  WithContext("saving model " + path.string(), [&] { WriteModel(model).Save(path); });
}

std::string SerializeModel(const VoxfaceModel& model) {
  return WithContext("serialising model", [&] { return WriteModel(model).Serialize(); });
}

namespace {
VoxfaceModel ReadModel(const ModelReader& r);
}  // namespace

VoxfaceModel LoadModel(const std::filesystem::path& path) { return ReadModel(ModelReader::Load(path)); }

VoxfaceModel ParseModel(std::string bytes, const std::string& source) {
  return ReadModel(ModelReader::Parse(std::move(bytes), source));
}

namespace {
VoxfaceModel ReadModel(const ModelReader& r) {
  const std::vector<std::int64_t> schema = r.GetInts("model.schema");
  if (schema.size() != 1 || schema[0] != kSchema)
    Fail("{}: model schema {} is not supported (this build reads {})", r.source(),
         schema.empty() ? std::string("(empty)") : std::to_string(schema[0]), kSchema);
  VoxfaceModel m;
  const std::vector<std::int64_t> fps = r.GetInts("model.fps");
  if (fps.size() != 2) Fail("{}: section 'model.fps' holds {} values, expected 2", r.source(),
                            fps.size());
  m.frame_rate.num = fps[0];
  m.frame_rate.den = fps[1];
  const std::vector<std::int64_t> edges = r.GetInts("mesh.edges");
  if (edges.size() % 2 != 0)
    Fail("{}: section 'mesh.edges' holds an odd number of indices", r.source());
  for (std::size_t e = 0; e < edges.size(); e += 2) {
    if (edges[e] < 0 || edges[e + 1] < 0 || edges[e] > INT32_MAX || edges[e + 1] > INT32_MAX)
      Fail("{}: mesh edge {} has an out-of-range index", r.source(), e / 2);
    m.mesh_edges.push_back({static_cast<int>(edges[e]), static_cast<int>(edges[e + 1])});
  }
  m.face_space = GetFaceSpace(r, "face");
  m.feature_config = r.GetJson("audio.config");
  m.feature_columns = r.GetLines("audio.columns");
  m.facial = GetHmm(r, "hmm.facial");
  m.vocal = GetHmm(r, "hmm.vocal");
  m.remap = r.GetString("hmm.remap");
  m.reference_png = r.GetBytes("reference.png");
  m.reference_points = r.GetMatrix("reference.points");
  if (m.reference_points.rows() == 0) m.reference_points.resize(0, 0);
  m.provenance = r.GetJson("provenance");
  WithContext(r.source(), [&] { m.Validate(); });
  return m;
}
}  // namespace

}  // namespace vox::model
