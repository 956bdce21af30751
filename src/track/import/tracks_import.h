// Tracks made by other tools, read into the same Tracks structure so users can train from them
// (issue 4 item 6): OpenFace 2.0 FeatureExtraction CSVs, plain per-frame point CSVs, and the
// JSON `voxface track` writes. Each reader has a twin that parses text already in memory
// (`source` names it in errors), which the path readers use and the fuzz targets call.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "track/tracks.h"

namespace vox::track {

struct ImportOptions {
  // Frame rate for files that carry no timestamps (plain CSV); 25 = PAL and the GRID corpus.
  double fps = 25;
};

// OpenFace 2.0 CSV: columns frame, timestamp, confidence, success, x_0..x_67, y_0..y_67 (header
// names may have leading spaces; other columns are ignored). Points are the iBUG 68 in order,
// named as the dlib backend names them (track/ibug68.h); a frame with success = 0 gets
// confidence 0. When the file holds several faces (face_id), the lowest id is kept.
// Registration uses ibug68::StableIndices (eye corners, nose bridge and tip, nostrils).
Tracks ReadOpenFaceCsv(const std::filesystem::path& path, const ImportOptions& options = {});

// Plain CSV: the first column is the frame, then x, y per point. With a header, points are named
// by the NAME_x / NAME_y columns and optional `time` and NAME_conf columns are used (so our own
// tracks.csv reads back); without one, points are p0, p1, ... and confidence is 1.
Tracks ReadPointsCsv(const std::filesystem::path& path, const ImportOptions& options = {});

// Our own JSON (track::WriteTracksJson): {"fps", "points", "edges", "frames": [{"time", "x",
// "y", "conf"}, ...]}; "rx"/"ry" are recomputed by registration, as for the CSVs.
Tracks ReadTracksJson(const std::filesystem::path& path, const ImportOptions& options = {});

// A tracks file in any of the formats, chosen by content: JSON (first non-blank character '{'),
// an OpenFace 2.0 CSV (has `success` and `x_0` columns) or a plain / voxface points CSV. `fps`
// is used by formats without timestamps.
Tracks ReadTracksFile(const std::filesystem::path& path, double fps);

// The same readers on text in memory.
Tracks ParseOpenFaceCsv(std::string_view text, const std::string& source, const ImportOptions& options = {});
Tracks ParsePointsCsv(std::string_view text, const std::string& source, const ImportOptions& options = {});
Tracks ParseTracksJson(std::string_view text, const std::string& source, const ImportOptions& options = {});
Tracks ParseTracks(std::string_view text, const std::string& source, double fps);

}  // namespace vox::track
