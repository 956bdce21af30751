#include "features/feature_test_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <sndfile.h>

namespace vox::features::testing {

std::string SharedPath(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(VOX_SHARED_DIR) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

Eigen::MatrixXd ReadCsvMatrix(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(std::move(row));
  }
  Eigen::MatrixXd m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) m(r, c) = rows[r][c];
  return m;
}

std::vector<float> ReadWav(const std::string& path, int* sample_rate) {
  SF_INFO info{};
  SNDFILE* f = sf_open(path.c_str(), SFM_READ, &info);
  if (f == nullptr) return {};
  std::vector<float> interleaved(static_cast<std::size_t>(info.frames) * info.channels);
  sf_readf_float(f, interleaved.data(), info.frames);
  sf_close(f);
  std::vector<float> mono(info.frames);
  for (sf_count_t i = 0; i < info.frames; ++i) mono[i] = interleaved[i * info.channels];
  *sample_rate = info.samplerate;
  return mono;
}

std::vector<float> HarmonicSignal(double f0, int sample_rate, double seconds, double amplitude) {
  const int n = static_cast<int>(seconds * sample_rate);
  std::vector<float> x(n);
  double norm = 0.0;
  for (int h = 1; h * f0 < 4000.0; ++h) norm += 1.0 / h;
  for (int i = 0; i < n; ++i) {
    double v = 0.0;
    for (int h = 1; h * f0 < 4000.0; ++h)
      v += std::sin(2.0 * std::numbers::pi * h * f0 * i / sample_rate + 0.3 * h) / h;
    x[i] = static_cast<float>(amplitude * v / norm);
  }
  return x;
}

std::vector<float> SynthVowel(double f0, const std::vector<double>& formants,
                              const std::vector<double>& bandwidths, int sample_rate,
                              double seconds) {
  const int n = static_cast<int>(seconds * sample_rate);
  std::vector<double> y(n, 0.0);
  const int period = static_cast<int>(std::lround(sample_rate / f0));
  for (int i = 0; i < n; i += period) y[i] = 1.0;
  for (int i = 1; i < n; ++i) y[i] += 0.97 * y[i - 1];  // source tilt
  for (std::size_t j = 0; j < formants.size(); ++j) {
    // Resonator y[n] = A x[n] + B y[n-1] + C y[n-2] with unit gain at DC (Klatt 1980).
    const double r = std::exp(-std::numbers::pi * bandwidths[j] / sample_rate);
    const double b = 2.0 * r * std::cos(2.0 * std::numbers::pi * formants[j] / sample_rate);
    const double c = -r * r;
    const double a = 1.0 - b - c;
    double y1 = 0.0, y2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double v = a * y[i] + b * y1 + c * y2;
      y2 = y1;
      y1 = v;
      y[i] = v;
    }
  }
  double peak = 0.0;
  for (double v : y) peak = std::max(peak, std::abs(v));
  std::vector<float> x(n);
  for (int i = 0; i < n; ++i) x[i] = static_cast<float>(0.5 * y[i] / peak);
  return x;
}

FeatureTable ExtractInBlocks(const std::vector<float>& x, const FeaturePipelineOptions& options,
                             std::size_t block, int rate) {
  FeaturePipeline pipeline(options, rate, "test");
  FeatureTable table;
  for (std::size_t i = 0; i < x.size(); i += block)
    pipeline.Push(&x[i], std::min(block, x.size() - i), &table);
  pipeline.Finish(&table);
  return table;
}

}  // namespace vox::features::testing
