// Readers for tracks made by other tools.
#include "track/import/tracks_import.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "track/face_template.h"
#include "track/ibug68.h"

namespace vox::track {

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(Trim(f));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::optional<double> Number(const std::string& s) {
  double v = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Lines of a CSV (blank lines skipped), each split into trimmed fields.
std::vector<std::vector<std::string>> ReadRows(std::string_view text, const std::string& source) {
  std::stringstream ss{std::string(text)};
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(ss, line))
    if (!Trim(line).empty()) rows.push_back(SplitCsv(line));
  if (rows.empty()) Fail("{}: empty file", source);
  return rows;
}

double Field(const std::vector<std::string>& row, int col, const std::string& source, size_t line) {
  if (col >= static_cast<int>(row.size())) Fail("{}:{}: too few columns", source, line);
  const auto v = Number(row[col]);
  if (!v) Fail("{}:{}: '{}' is not a number", source, line, row[col]);
  return *v;
}

// The head-stable points of a named point set: the template's or the iBUG 68's.
std::vector<int> StableByName(const Tracks& tr) {
  if (ibug68::IsIbug68(tr.names)) return ibug68::StableIndices();
  std::vector<int> out;
  for (const TemplatePoint& p : DefaultFaceTemplate().points)
    if (p.stable)
      for (int k = 0; k < tr.points(); ++k)
        if (tr.names[k] == p.name) out.push_back(k);
  return out.size() >= 2 ? out : std::vector<int>{};
}

}  // namespace

Tracks ReadOpenFaceCsv(const std::filesystem::path& path, const ImportOptions& options) {
  return ParseOpenFaceCsv(ReadFile(path), path.string(), options);
}

Tracks ReadPointsCsv(const std::filesystem::path& path, const ImportOptions& options) {
  return ParsePointsCsv(ReadFile(path), path.string(), options);
}

Tracks ReadTracksJson(const std::filesystem::path& path, const ImportOptions& options) {
  return ParseTracksJson(ReadFile(path), path.string(), options);
}

Tracks ReadTracksFile(const std::filesystem::path& path, double fps) {
  return ParseTracks(ReadFile(path), path.string(), fps);
}

Tracks ParseOpenFaceCsv(std::string_view text, const std::string& source, const ImportOptions&) {
  const auto rows = ReadRows(text, source);
  std::map<std::string, int> col;
  for (size_t c = 0; c < rows[0].size(); ++c) col[rows[0][c]] = static_cast<int>(c);
  auto need = [&](const std::string& name) {
    const auto it = col.find(name);
    if (it == col.end()) Fail("{}: not an OpenFace CSV (no '{}' column)", source, name);
    return it->second;
  };
  const int c_time = need("timestamp"), c_conf = need("confidence"), c_ok = need("success");
  need("frame");
  const int c_face = col.count("face_id") ? col["face_id"] : -1;
  std::vector<int> cx(68), cy(68);
  for (int k = 0; k < 68; ++k) cx[k] = need(fmt::format("x_{}", k)), cy[k] = need(fmt::format("y_{}", k));
  double keep_face = 1e300;
  if (c_face >= 0)
    for (size_t r = 1; r < rows.size(); ++r) keep_face = std::min(keep_face, Field(rows[r], c_face, source, r + 1));
  std::vector<size_t> use;
  for (size_t r = 1; r < rows.size(); ++r)
    if (c_face < 0 || Field(rows[r], c_face, source, r + 1) == keep_face) use.push_back(r);
  if (use.empty()) Fail("{}: no frames", source);
  Tracks tr;
  tr.names = ibug68::Names();
  tr.edges = ibug68::Edges();
  tr.Resize(static_cast<int>(use.size()), 68);
  for (size_t t = 0; t < use.size(); ++t) {
    const auto& row = rows[use[t]];
    tr.time_s[t] = Field(row, c_time, source, use[t] + 1);
    const bool ok = Field(row, c_ok, source, use[t] + 1) != 0;
    const double conf = std::clamp(Field(row, c_conf, source, use[t] + 1), 0.0, 1.0);
    for (int k = 0; k < 68; ++k) {
      tr.x(t, k) = Field(row, cx[k], source, use[t] + 1);
      tr.y(t, k) = Field(row, cy[k], source, use[t] + 1);
      tr.conf(t, k) = ok ? conf : 0.0;
    }
  }
  // Frame rate from the median timestamp step (OpenFace writes no rate of its own).
  std::vector<double> steps;
  for (size_t t = 1; t < tr.time_s.size(); ++t) steps.push_back(tr.time_s[t] - tr.time_s[t - 1]);
  std::sort(steps.begin(), steps.end());
  tr.fps = steps.empty() || !(steps[steps.size() / 2] > 0) ? ImportOptions{}.fps : 1.0 / steps[steps.size() / 2];
  RegisterTracks(ibug68::StableIndices(), &tr);
  return tr;
}

Tracks ParsePointsCsv(std::string_view text, const std::string& source, const ImportOptions& options) {
  if (!(options.fps > 0)) Fail("import: frame rate must be positive");
  const auto rows = ReadRows(text, source);
  const bool header = rows[0].size() > 1 && !Number(rows[0][1]);
  Tracks tr;
  std::vector<int> cx, cy, cc;
  int c_time = -1;
  if (header) {
    std::map<std::string, int> col;
    for (size_t c = 0; c < rows[0].size(); ++c) col[rows[0][c]] = static_cast<int>(c);
    if (col.count("time")) c_time = col["time"];
    for (size_t c = 1; c < rows[0].size(); ++c) {
      const std::string& h = rows[0][c];
      if (h.size() < 3 || h.substr(h.size() - 2) != "_x") continue;
      const std::string name = h.substr(0, h.size() - 2);
      if (!col.count(name + "_y")) Fail("{}: column {} has no {}_y", source, h, name);
      tr.names.push_back(name);
      cx.push_back(static_cast<int>(c));
      cy.push_back(col[name + "_y"]);
      cc.push_back(col.count(name + "_conf") ? col[name + "_conf"] : -1);
    }
    if (tr.names.empty()) Fail("{}: header names no NAME_x / NAME_y columns", source);
  } else {
    const int n = static_cast<int>(rows[0].size()) - 1;
    if (n < 2 || n % 2) Fail("{}: expected frame then x,y per point, got {} columns", source, n + 1);
    for (int k = 0; k < n / 2; ++k) {
      tr.names.push_back(fmt::format("p{}", k));
      cx.push_back(1 + 2 * k), cy.push_back(2 + 2 * k), cc.push_back(-1);
    }
  }
  const int first = header ? 1 : 0;
  const int frames = static_cast<int>(rows.size()) - first;
  if (frames < 1) Fail("{}: no frames", source);
  // Every row must hold every column before the T x K matrices exist: a wide header over many
  // short rows would otherwise ask for far more memory than the file could ever fill.
  int columns = std::max(c_time, 0);
  for (int k = 0; k < tr.points(); ++k) columns = std::max({columns, cx[k], cy[k], cc[k]});
  for (int t = 0; t < frames; ++t)
    if (static_cast<int>(rows[first + t].size()) <= columns)
      Fail("{}:{}: too few columns ({}, the header needs {})", source, first + t + 1,
           rows[first + t].size(), columns + 1);
  tr.Resize(frames, tr.points());
  tr.fps = options.fps;
  for (int t = 0; t < frames; ++t) {
    const auto& row = rows[first + t];
    const size_t line = first + t + 1;
    const double frame = Field(row, 0, source, line);
    tr.time_s[t] = c_time >= 0 ? Field(row, c_time, source, line) : frame / options.fps;
    for (int k = 0; k < tr.points(); ++k) {
      tr.x(t, k) = Field(row, cx[k], source, line);
      tr.y(t, k) = Field(row, cy[k], source, line);
      tr.conf(t, k) = cc[k] >= 0 ? std::clamp(Field(row, cc[k], source, line), 0.0, 1.0) : 1.0;
    }
  }
  RegisterTracks(StableByName(tr), &tr);
  return tr;
}

Tracks ParseTracksJson(std::string_view text, const std::string& source, const ImportOptions& options) {
  using nlohmann::json;
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for 1e999
    std::string why = e.what();
    if (const auto end = why.find("] "); why.starts_with("[json.") && end != std::string::npos)
      why.erase(0, end + 2);  // nlohmann's "[json.exception.parse_error.101] " tag
    Fail("{}: not valid JSON ({})", source, why);
  }
  if (!j.is_object() || !j.contains("points") || !j.contains("frames"))
    Fail("{}: not a tracks JSON (an object with \"points\" and \"frames\")", source);
  Tracks tr;
  if (!j["points"].is_array()) Fail("{}: \"points\" must be an array of point names", source);
  for (const json& name : j["points"]) {
    if (!name.is_string()) Fail("{}: \"points\" must hold point names", source);
    tr.names.push_back(name.get<std::string>());
  }
  const json& frames = j["frames"];
  if (tr.names.empty() || !frames.is_array() || frames.empty())
    Fail("{}: no points or no frames", source);
  const auto k_count = tr.names.size();
  auto numbers = [&](const json& f, const char* key, std::size_t t, bool required) {
    if (!f.contains(key)) {
      if (required) Fail("{}: frame {} has no \"{}\"", source, t, key);
      return false;
    }
    const json& v = f[key];
    if (!v.is_array() || v.size() != k_count)
      Fail("{}: frame {} \"{}\" must hold {} numbers", source, t, key, k_count);
    for (const json& x : v)
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        Fail("{}: frame {} \"{}\" holds a value that is not a finite number", source, t, key);
    return true;
  };
  // Every frame is checked before the T x K matrices are allocated.
  for (std::size_t t = 0; t < frames.size(); ++t) {
    if (!frames[t].is_object()) Fail("{}: frame {} is not an object", source, t);
    numbers(frames[t], "x", t, true), numbers(frames[t], "y", t, true);
  }
  tr.fps = options.fps;
  if (j.contains("fps")) {
    if (!j["fps"].is_number() || !(j["fps"].get<double>() > 0) || !std::isfinite(j["fps"].get<double>()))
      Fail("{}: \"fps\" must be a positive number", source);
    tr.fps = j["fps"].get<double>();
  }
  if (!(tr.fps > 0)) Fail("import: frame rate must be positive");
  if (j.contains("edges")) {
    if (!j["edges"].is_array()) Fail("{}: \"edges\" must be an array of [a, b] pairs", source);
    for (const json& e : j["edges"]) {
      if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer())
        Fail("{}: an edge must be [a, b], two point indices", source);
      const auto a = e[0].get<std::int64_t>(), b = e[1].get<std::int64_t>();
      if (a < 0 || b < 0 || a >= static_cast<std::int64_t>(k_count) ||
          b >= static_cast<std::int64_t>(k_count) || a == b)
        Fail("{}: edge [{}, {}] is not two distinct points among {}", source, a, b, k_count);
      tr.edges.push_back({static_cast<int>(a), static_cast<int>(b)});
    }
  }
  tr.Resize(static_cast<int>(frames.size()), static_cast<int>(k_count));
  for (std::size_t t = 0; t < frames.size(); ++t) {
    const json& f = frames[t];
    tr.time_s[t] = static_cast<double>(t) / tr.fps;
    if (f.contains("time")) {
      if (!f["time"].is_number() || !std::isfinite(f["time"].get<double>()))
        Fail("{}: frame {} \"time\" is not a finite number", source, t);
      tr.time_s[t] = f["time"].get<double>();
    }
    const bool has_conf = numbers(f, "conf", t, false);
    for (std::size_t k = 0; k < k_count; ++k) {
      const auto r = static_cast<Eigen::Index>(t), c = static_cast<Eigen::Index>(k);
      tr.x(r, c) = f["x"][k].get<double>();
      tr.y(r, c) = f["y"][k].get<double>();
      tr.conf(r, c) = has_conf ? std::clamp(f["conf"][k].get<double>(), 0.0, 1.0) : 1.0;
    }
  }
  RegisterTracks(StableByName(tr), &tr);
  return tr;
}

Tracks ParseTracks(std::string_view text, const std::string& source, double fps) {
  ImportOptions options;
  options.fps = fps;
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return ParseTracksJson(text, source, options);
  // OpenFace headers carry spaces after the commas (" success", " x_0").
  std::string squeezed;
  for (char c : text.substr(0, text.find('\n')))
    if (c != ' ' && c != '\r') squeezed += c;
  squeezed = "," + squeezed + ",";
  const bool openface = squeezed.find(",success,") != std::string::npos &&
                        squeezed.find(",x_0,") != std::string::npos;
  return openface ? ParseOpenFaceCsv(text, source, options) : ParsePointsCsv(text, source, options);
}

}  // namespace vox::track
