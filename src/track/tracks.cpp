// Tracks: registration of head motion and the CSV/JSON writers.
#include "track/tracks.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_format.h"
#include "core/numeric.h"

namespace vox::track {

void Tracks::Resize(int t, int k) {
  for (Eigen::MatrixXd* m : {&x, &y, &rx, &ry, &conf}) m->setZero(t, k);
  time_s.assign(t, 0.0);
  head.assign(t, Similarity{});
}

void RegisterTracks(const std::vector<int>& stable, Tracks* tr) {
  const int t_count = tr->frames(), k_count = tr->points();
  std::vector<int> idx = stable;
  if (idx.empty())
    for (int k = 0; k < k_count; ++k) idx.push_back(k);
  // The reference pose is the first frame with any confidence on the stable points (frames
  // before the face was found carry none).
  int ref = 0;
  for (int t = 0; t < t_count; ++t) {
    bool any = false;
    for (int i : idx) any = any || tr->conf(t, i) > 0;
    if (any) {
      ref = t;
      break;
    }
  }
  std::vector<cv::Point2d> from(idx.size()), to(idx.size());
  std::vector<double> w(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) from[i] = {tr->x(ref, idx[i]), tr->y(ref, idx[i])};
  tr->head.assign(t_count, Similarity{});
  tr->rx.resize(t_count, k_count);
  tr->ry.resize(t_count, k_count);
  Similarity last;
  for (int t = 0; t < t_count; ++t) {
    for (size_t i = 0; i < idx.size(); ++i) {
      to[i] = {tr->x(t, idx[i]), tr->y(t, idx[i])};
      // Both ends must be trusted: a point lost at the reference says nothing about the pose.
      w[i] = std::min(tr->conf(ref, idx[i]), tr->conf(t, idx[i]));
    }
    last = FitSimilarity(from, to, w, last);
    tr->head[t] = last;
    for (int k = 0; k < k_count; ++k) {
      const cv::Point2d r = last.ApplyInverse({tr->x(t, k), tr->y(t, k)});
      tr->rx(t, k) = r.x;
      tr->ry(t, k) = r.y;
    }
  }
}

namespace {

void RequireAllFinite(const Tracks& tr) {
  RequireFinite(tr.x, "tracks x");
  RequireFinite(tr.y, "tracks y");
  RequireFinite(tr.rx, "tracks rx");
  RequireFinite(tr.ry, "tracks ry");
  RequireFinite(tr.conf, "tracks conf");
  VOX_ASSERT(static_cast<int>(tr.time_s.size()) == tr.frames());
}

}  // namespace

void WriteTracksCsv(const Tracks& tr, const std::filesystem::path& path) {
  RequireAllFinite(tr);
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out << "frame,time";
  for (const std::string& n : tr.names)
    out << fmt::format(",{0}_x,{0}_y,{0}_rx,{0}_ry,{0}_conf", n);
  out << '\n';
  for (int t = 0; t < tr.frames(); ++t) {
    out << fmt::format("{},{:.6f}", t, tr.time_s[t]);
    for (int k = 0; k < tr.points(); ++k)
      out << fmt::format(",{:.3f},{:.3f},{:.3f},{:.3f},{:.3f}", tr.x(t, k), tr.y(t, k),
                         tr.rx(t, k), tr.ry(t, k), tr.conf(t, k));
    out << '\n';
  }
  file.Commit();
}

void WriteTracksJson(const Tracks& tr, const std::filesystem::path& path) {
  RequireAllFinite(tr);
  nlohmann::json j;
  j["fps"] = tr.fps;
  j["points"] = tr.names;
  j["edges"] = nlohmann::json::array();
  for (const auto& [a, b] : tr.edges) j["edges"].push_back({a, b});
  // Three decimals: a thousandth of a pixel is far below the tracker's accuracy.
  auto round3 = [](double v) { return std::round(v * 1000.0) / 1000.0; };
  nlohmann::json frames = nlohmann::json::array();
  for (int t = 0; t < tr.frames(); ++t) {
    nlohmann::json f;
    f["frame"] = t;
    f["time"] = tr.time_s[t];
    for (const char* key : {"x", "y", "rx", "ry", "conf"}) f[key] = nlohmann::json::array();
    for (int k = 0; k < tr.points(); ++k) {
      f["x"].push_back(round3(tr.x(t, k)));
      f["y"].push_back(round3(tr.y(t, k)));
      f["rx"].push_back(round3(tr.rx(t, k)));
      f["ry"].push_back(round3(tr.ry(t, k)));
      f["conf"].push_back(round3(tr.conf(t, k)));
    }
    frames.push_back(std::move(f));
  }
  j["frames"] = std::move(frames);
  WriteFileAtomically(path, j.dump(1) + "\n");
}

void WriteTracks(const Tracks& tr, const std::filesystem::path& path) {
  if (ChooseFormat(path, {".csv", ".json"}) == 0) return WriteTracksCsv(tr, path);
  WriteTracksJson(tr, path);
}

}  // namespace vox::track
