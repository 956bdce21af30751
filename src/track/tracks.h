// Tracked facial points, per frame: what `voxface track` writes and what the face stage trains
// from, whether made by our mesh tracker or imported from another tool (OpenFace, plain CSV).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/mesh_edge.h"
#include "track/registration.h"

namespace vox::track {

struct Tracks {
  std::vector<std::string> names;          // one per point, in column order
  std::vector<MeshEdge> edges;  // mesh edges (empty for imports without one)
  double fps = 0;
  std::vector<double> time_s;  // presentation time of each frame
  // T x K matrices (one row per frame, glossary.h). x, y: image pixels; rx, ry: the same points
  // in the head-fixed frame (frame 0's head pose), i.e. head[t]⁻¹ applied to (x, y).
  Eigen::MatrixXd x, y, rx, ry;
  Eigen::MatrixXd conf;        // [0, 1]; low where a point is lost, occluded or off-frame
  std::vector<Similarity> head;  // head pose: maps head-fixed coordinates to frame t's image

  int frames() const { return static_cast<int>(x.rows()); }
  int points() const { return static_cast<int>(names.size()); }
  // Allocates T x K matrices of zeros and identity poses.
  void Resize(int frames, int points);
};

// Fills `head`, `rx`, `ry` from x, y: per frame, a confidence-weighted similarity taking the
// `stable` points of the reference frame onto frame t (an empty `stable` uses every point). The
// reference is frame 0, or the first frame with confidence on a stable point when the face was
// found later; frames without confidence keep the last pose.
void RegisterTracks(const std::vector<int>& stable, Tracks* tracks);

// Writers, atomic (vox::AtomicFile). CSV: frame,time,NAME_x,NAME_y,NAME_rx,NAME_ry,NAME_conf...
// JSON: {"fps", "points", "edges", "frames": [{"frame","time","x","y","rx","ry","conf"}...]}.
void WriteTracksCsv(const Tracks& tracks, const std::filesystem::path& path);
void WriteTracksJson(const Tracks& tracks, const std::filesystem::path& path);
// Chooses the writer from the extension (.csv or .json); anything else is an error.
void WriteTracks(const Tracks& tracks, const std::filesystem::path& path);

}  // namespace vox::track
