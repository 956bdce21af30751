// Readers for tracks made by other tools.
#include "track/tracks_import.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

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
std::vector<std::vector<std::string>> ReadRows(const std::filesystem::path& path) {
  std::stringstream ss(ReadFile(path));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(ss, line))
    if (!Trim(line).empty()) rows.push_back(SplitCsv(line));
  if (rows.empty()) Fail("{}: empty file", path.string());
  return rows;
}

double Field(const std::vector<std::string>& row, int col, const std::filesystem::path& path, size_t line) {
  if (col >= static_cast<int>(row.size())) Fail("{}:{}: too few columns", path.string(), line);
  const auto v = Number(row[col]);
  if (!v) Fail("{}:{}: '{}' is not a number", path.string(), line, row[col]);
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

Tracks ReadOpenFaceCsv(const std::filesystem::path& path, const ImportOptions&) {
  const auto rows = ReadRows(path);
  std::map<std::string, int> col;
  for (size_t c = 0; c < rows[0].size(); ++c) col[rows[0][c]] = static_cast<int>(c);
  auto need = [&](const std::string& name) {
    const auto it = col.find(name);
    if (it == col.end()) Fail("{}: not an OpenFace CSV (no '{}' column)", path.string(), name);
    return it->second;
  };
  const int c_time = need("timestamp"), c_conf = need("confidence"), c_ok = need("success");
  need("frame");
  const int c_face = col.count("face_id") ? col["face_id"] : -1;
  std::vector<int> cx(68), cy(68);
  for (int k = 0; k < 68; ++k) cx[k] = need(fmt::format("x_{}", k)), cy[k] = need(fmt::format("y_{}", k));
  double keep_face = 1e300;
  if (c_face >= 0)
    for (size_t r = 1; r < rows.size(); ++r) keep_face = std::min(keep_face, Field(rows[r], c_face, path, r + 1));
  std::vector<size_t> use;
  for (size_t r = 1; r < rows.size(); ++r)
    if (c_face < 0 || Field(rows[r], c_face, path, r + 1) == keep_face) use.push_back(r);
  if (use.empty()) Fail("{}: no frames", path.string());
  Tracks tr;
  tr.names = ibug68::Names();
  tr.edges = ibug68::Edges();
  tr.Resize(static_cast<int>(use.size()), 68);
  for (size_t t = 0; t < use.size(); ++t) {
    const auto& row = rows[use[t]];
    tr.time_s[t] = Field(row, c_time, path, use[t] + 1);
    const bool ok = Field(row, c_ok, path, use[t] + 1) != 0;
    const double conf = std::clamp(Field(row, c_conf, path, use[t] + 1), 0.0, 1.0);
    for (int k = 0; k < 68; ++k) {
      tr.x(t, k) = Field(row, cx[k], path, use[t] + 1);
      tr.y(t, k) = Field(row, cy[k], path, use[t] + 1);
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

Tracks ReadPointsCsv(const std::filesystem::path& path, const ImportOptions& options) {
  if (!(options.fps > 0)) Fail("import: frame rate must be positive");
  const auto rows = ReadRows(path);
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
      if (!col.count(name + "_y")) Fail("{}: column {} has no {}_y", path.string(), h, name);
      tr.names.push_back(name);
      cx.push_back(static_cast<int>(c));
      cy.push_back(col[name + "_y"]);
      cc.push_back(col.count(name + "_conf") ? col[name + "_conf"] : -1);
    }
    if (tr.names.empty()) Fail("{}: header names no NAME_x / NAME_y columns", path.string());
  } else {
    const int n = static_cast<int>(rows[0].size()) - 1;
    if (n < 2 || n % 2) Fail("{}: expected frame then x,y per point, got {} columns", path.string(), n + 1);
    for (int k = 0; k < n / 2; ++k) {
      tr.names.push_back(fmt::format("p{}", k));
      cx.push_back(1 + 2 * k), cy.push_back(2 + 2 * k), cc.push_back(-1);
    }
  }
  const int first = header ? 1 : 0;
  const int frames = static_cast<int>(rows.size()) - first;
  if (frames < 1) Fail("{}: no frames", path.string());
  tr.Resize(frames, tr.points());
  tr.fps = options.fps;
  for (int t = 0; t < frames; ++t) {
    const auto& row = rows[first + t];
    const size_t line = first + t + 1;
    const double frame = Field(row, 0, path, line);
    tr.time_s[t] = c_time >= 0 ? Field(row, c_time, path, line) : frame / options.fps;
    for (int k = 0; k < tr.points(); ++k) {
      tr.x(t, k) = Field(row, cx[k], path, line);
      tr.y(t, k) = Field(row, cy[k], path, line);
      tr.conf(t, k) = cc[k] >= 0 ? std::clamp(Field(row, cc[k], path, line), 0.0, 1.0) : 1.0;
    }
  }
  RegisterTracks(StableByName(tr), &tr);
  return tr;
}

Tracks ReadTracksFile(const std::filesystem::path& path, double fps) {
  std::ifstream in(path);
  if (!in) Fail("{}: cannot open tracks file", path.string());
  std::string header;
  std::getline(in, header);
  // OpenFace headers carry spaces after the commas (" success", " x_0").
  std::string squeezed;
  for (char c : header)
    if (c != ' ' && c != '\r') squeezed += c;
  squeezed = "," + squeezed + ",";
  const bool openface = squeezed.find(",success,") != std::string::npos &&
                        squeezed.find(",x_0,") != std::string::npos;
  ImportOptions options;
  options.fps = fps;
  return openface ? ReadOpenFaceCsv(path, options) : ReadPointsCsv(path, options);
}

}  // namespace vox::track
