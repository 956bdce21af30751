// fuzz_make_seeds OUT DEFAULT_MODEL: writes the seed inputs that the project's own code makes (fuzz/make-seeds.sh
// adds the media the ffmpeg CLI makes) into OUT/<target>/. Every seed is small on purpose: the
// fuzzer runs each seed thousands of times a second, and mutations of a 1 KB model reach every
// section as well as mutations of the 640 KB default one do.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sndfile.h>

#include "features/feature_config_json.h"
#include "model/feature_transform.h"
#include "features/feature_pipeline.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "model/voxface_model.h"
#include "track/face_template.h"
#include "track/ibug68.h"
#include "track/tracks.h"

namespace fs = std::filesystem;
using namespace vox;

namespace {

// A 2 x 2 PNG, as the model's reference image section holds one (an encoded video frame).
std::vector<std::uint8_t> TinyPng() {
  std::vector<std::uint8_t> png;
  cv::imencode(".png", cv::Mat(2, 2, CV_8UC3, cv::Scalar(90, 120, 200)), png);
  return png;
}

hmm::GaussianHmm SmallHmm(int n, int d, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  hmm::GaussianHmm m;
  m.initial = Eigen::VectorXd::Constant(n, 1.0 / n);
  m.transition = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return u(rng); });
  for (int i = 0; i < n; ++i) m.transition.row(i) /= m.transition.row(i).sum();
  for (int i = 0; i < n; ++i)
    m.outputs.push_back({Eigen::VectorXd::NullaryExpr(d, [&] { return u(rng) - 0.5; }),
                         Eigen::MatrixXd::Identity(d, d) * (0.5 + u(rng))});
  return m;
}

// A model Animator accepts: 4 points, its feature columns those of `features` at 16 kHz.
model::VoxfaceModel TinyModel(const features::FeaturePipelineOptions& features, int states, bool image) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  Eigen::MatrixXd clip(20, 8);
  for (int t = 0; t < 20; ++t)
    for (int c = 0; c < 8; ++c) clip(t, c) = 50 + 7 * c + g(rng) * (c + 1);
  model::VoxfaceModel m;
  m.mesh_edges = {{0, 1}, {1, 2}, {2, 3}};
  m.face_space = face::FaceSpace::Fit({clip}, {"lip_top", "lip_bottom", "corner_l", "corner_r"}, {});
  m.feature_config = features::FeatureConfigToJson(features);
  m.feature_columns = features::FeaturePipeline(features, 16000, "seed").column_names();
  m.facial = SmallHmm(states, 2 * m.face_space.components(), rng);
  m.vocal = SmallHmm(states, static_cast<int>(m.feature_columns.size()), rng);
  m.vocal.initial = m.facial.initial;
  m.vocal.transition = m.facial.transition;
  m.remap = image ? "hard" : "soft";
  if (image) {
    m.reference_png = TinyPng();
    m.reference_points = Eigen::MatrixXd::Constant(4, 2, 0.5);
  }
  // No controls calibration: the controls then calibrate on the states, weighted by the
  // occupancy an older model recorded (controls/calibration.cpp), which the fuzzer should reach.
  m.provenance = {{"seed", "fuzz/make_seeds.cpp"},
                  {"vocal_remap", {{"occupancy", std::vector<double>(static_cast<std::size_t>(states), 10.0)}}}};
  return m;
}

track::Tracks SmallTracks(std::vector<std::string> names) {
  track::Tracks tr;
  tr.names = std::move(names);
  tr.fps = 25;
  tr.Resize(2, tr.points());
  for (int t = 0; t < 2; ++t) {
    tr.time_s[t] = t / 25.0;
    for (int k = 0; k < tr.points(); ++k) {
      tr.x(t, k) = 100 + 3 * k + t;
      tr.y(t, k) = 80 + 2 * (k % 7) - 0.5 * t;
      tr.conf(t, k) = 1;
    }
  }
  track::RegisterTracks({}, &tr);
  return tr;
}

// An OpenFace 2.0 FeatureExtraction CSV of two frames (its header spacing included).
std::string OpenFaceCsv() {
  std::string s = "frame, face_id, timestamp, confidence, success";
  for (const char* axis : {"x", "y"})
    for (int k = 0; k < 68; ++k) s += fmt::format(", {}_{}", axis, k);
  s += "\n";
  for (int t = 0; t < 2; ++t) {
    s += fmt::format("{}, 0, {:.3f}, 0.98, 1", t + 1, t * 0.04);
    for (int axis = 0; axis < 2; ++axis)
      for (int k = 0; k < 68; ++k) s += fmt::format(", {:.1f}", 100.0 + axis * 20 + k + t);
    s += "\n";
  }
  return s;
}

void WriteWav(const fs::path& path, int format, int rate, int channels, int frames) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
  if (f == nullptr) Fail("{}: {}", path.string(), sf_strerror(nullptr));
  std::vector<float> s(static_cast<std::size_t>(frames * channels));
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = static_cast<float>(0.5 * std::sin(0.05 * i));
  sf_writef_float(f, s.data(), frames);
  sf_close(f);
}

void Make(const fs::path& out, const fs::path& default_model) {
  auto dir = [&](const std::string& target) {
    fs::create_directories(out / target);
    return out / target;
  };
  features::FeaturePipelineOptions energy_only;
  energy_only.features.groups = {features::FeatureGroup::kEnergy};
  const features::FeaturePipelineOptions defaults;
  // The container target gets only the 4 KB model: the 18 KB one (22 feature dimensions) adds
  // nothing to the sections' checks and runs 4x slower; the animate target needs its features.
  for (const std::string target : {"fuzz_model", "fuzz_model_animate"})
    model::SaveModel(TinyModel(energy_only, 2, true), dir(target) / "energy-2states-png.vxf");
  model::SaveModel(TinyModel(defaults, 3, false), dir("fuzz_model_animate") / "default-features-3states.vxf");
  // An adapted model (voxface adapt): its feature transform, which the model's Validate checks
  // and Animator applies.
  model::VoxfaceModel adapted = TinyModel(defaults, 3, false);
  const auto dims = static_cast<Eigen::Index>(adapted.feature_columns.size());
  model::FeatureTransform transform;
  transform.blocks.push_back({0, 1.1 * Eigen::MatrixXd::Identity(dims, dims), Eigen::VectorXd::Constant(dims, 0.1)});
  for (Eigen::Index i = 0; i + 1 < dims; ++i) transform.blocks[0].A(i, i + 1) = 0.05;
  adapted.feature_config["fmllr"] = model::ToJson(transform);
  model::SaveModel(adapted, dir("fuzz_model_animate") / "default-features-fmllr.vxf");

  features::FeaturePipelineOptions every;
  every.features.groups = features::ParseFeatureGroups("rasta-plp,plp,lpc,lpcc,formants,energy,bands,pitch");
  every.deltas = every.normalize = true;
  WriteFileAtomically(dir("fuzz_feature_config") / "default.json", features::FeatureConfigToJson(defaults).dump());
  WriteFileAtomically(dir("fuzz_feature_config") / "every-group.json", features::FeatureConfigToJson(every).dump());

  const fs::path tracks = dir("fuzz_tracks");
  track::WriteTracksCsv(SmallTracks({"eye_l_outer", "nose_tip", "chin"}), tracks / "voxface-tracks.csv");
  track::WriteTracksJson(SmallTracks({"eye_l_outer", "nose_tip", "chin"}), tracks / "voxface-tracks.json");
  WriteFileAtomically(tracks / "plain-no-header.csv", "0,10,20,30,40\n1,11,21,31,41\n");
  WriteFileAtomically(tracks / "openface.csv", OpenFaceCsv());

  const track::FaceTemplate& face = track::DefaultFaceTemplate();
  nlohmann::json init;
  for (int k : {0, 3, 7}) init[face.points[k].name] = {120.5 + k, 96.25 + 2 * k};
  WriteFileAtomically(dir("fuzz_init_points") / "three-points.json", init.dump(1) + "\n");

  const fs::path snd = dir("fuzz_audio_sndfile");
  WriteWav(snd / "pcm16-mono.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 16000, 1, 200);
  // A float WAV carries a PEAK chunk with the time it was written: the one seed a refresh changes.
  WriteWav(snd / "float-stereo.wav", SF_FORMAT_WAV | SF_FORMAT_FLOAT, 44100, 2, 100);
  WriteWav(snd / "pcm24.aiff", SF_FORMAT_AIFF | SF_FORMAT_PCM_24, 22050, 1, 100);
  WriteWav(snd / "mono.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 8000, 1, 400);
  WriteWav(snd / "ulaw.au", SF_FORMAT_AU | SF_FORMAT_ULAW, 8000, 1, 200);

  // The default model's provenance: recorded options, clips, controls calibration, credits.
  const model::VoxfaceModel shipped = model::LoadModel(default_model);
  WriteFileAtomically(dir("fuzz_provenance") / "default-model.json", shipped.provenance.dump(1) + "\n");

  // fuzz_cli_values: the first byte picks the parser (fuzz_cli_values.cpp).
  const fs::path cli = dir("fuzz_cli_values");
  const std::vector<std::string> values = {"30000/1001", "rasta-plp,lpcc,energy", "tsv", "GHX", "soft",
                                           "entropic", "kmeans", "rg", "tracker=mesh\nthreads=2\n"};
  for (std::size_t i = 0; i < values.size(); ++i)
    WriteFileAtomically(cli / fmt::format("parser-{}.txt", i), std::string(1, static_cast<char>(i)) + values[i]);

  // Raw PCM seeds: fuzz_audio_raw reads the rate and channel count from the first 3 bytes.
  std::string raw = {static_cast<char>(0x80), 0x3e, 1};  // 16000 Hz, 1 channel
  for (int i = 0; i < 400; ++i) {
    const auto v = static_cast<std::int16_t>(8000 * std::sin(0.07 * i));
    raw += static_cast<char>(v & 0xff);
    raw += static_cast<char>((v >> 8) & 0xff);
  }
  WriteFileAtomically(dir("fuzz_audio_raw") / "s16le-16k-mono.raw", raw);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR DEFAULT_MODEL\n");
    return 2;
  }
  try {
    Make(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", DescribeException(e).c_str());
    return 1;
  }
  return 0;
}
