#include "pipeline/clip_pack.h"

#include "core/error.h"
#include "core/pack.h"

namespace vox::pipeline {

std::string PackClip(const ClipData& c) {
  Packer p;
  p.Text(c.name);
  p.Text(c.tracks_file);
  p.Int(c.frame_rate.num);
  p.Int(c.frame_rate.den);
  p.Strings(c.point_names);
  std::vector<int> edges;
  for (const MeshEdge& e : c.mesh_edges) edges.insert(edges.end(), {e.a, e.b});
  p.Ints(edges);
  p.Matrix(c.points);
  p.Matrix(c.image_points);
  p.Vector(c.confidence);
  p.Matrix(c.features);
  p.Strings(c.feature_columns);
  p.Int(static_cast<std::int64_t>(c.audio_copies.size()));
  for (const Eigen::MatrixXd& m : c.audio_copies) p.Matrix(m);
  p.Strings(c.audio_copy_names);
  p.Doubles(c.stddev_floor);
  p.Doubles(c.voiced_f0);
  p.Int(c.audio_frames);
  return p.Take();
}

ClipData UnpackClip(std::string_view bytes, const std::string& what) {
  Unpacker u(bytes, what);
  ClipData c;
  c.name = u.Text();
  c.tracks_file = u.Text();
  c.frame_rate.num = u.Int();
  c.frame_rate.den = u.Int();
  c.point_names = u.Strings();
  const std::vector<int> edges = u.Ints();
  if (edges.size() % 2) Fail("{}: an odd number of mesh edge ends", what);
  for (size_t k = 0; k < edges.size(); k += 2) c.mesh_edges.push_back({edges[k], edges[k + 1]});
  c.points = u.Matrix();
  c.image_points = u.Matrix();
  c.confidence = u.Vector();
  c.features = u.Matrix();
  c.feature_columns = u.Strings();
  const std::int64_t copies = u.Int();
  if (copies < 0 || copies > 1000) Fail("{}: {} audio copies", what, copies);
  for (std::int64_t k = 0; k < copies; ++k) c.audio_copies.push_back(u.Matrix());
  c.audio_copy_names = u.Strings();
  c.stddev_floor = u.Doubles();
  c.voiced_f0 = u.Doubles();
  c.audio_frames = static_cast<int>(u.Int());
  u.Finish();
  return c;
}

}  // namespace vox::pipeline
