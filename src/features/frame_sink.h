// Where feature rows go: a streaming consumer, so a pipeline over an hour of audio can write
// each row as it is produced. FeatureTable collects rows in memory (tests, library callers);
// NormalizingSink buffers the utterance, applies the optional per-utterance mean and variance
// normalisation (cepstral mean/variance normalisation on every column) and forwards it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace vox::features {

struct NormalizationOptions {
  // true: zero mean per column, the usual channel compensation for cepstra.
  bool mean = true;
  // true: unit variance per column, so no feature dominates the HMM's Gaussians by scale.
  bool variance = true;
  // 1e-10: a column whose standard deviation is below this (constant, e.g. voicing in a
  // silent file) is only mean-removed instead of being blown up.
  double min_stddev = 1e-10;
  // Per column, the smallest s.d. a column is divided by (empty: min_stddev's rule alone). A
  // model trained with variance normalisation records half its training utterances'
  // median s.d. (pipeline/clip_data.h, kStddevFloorFraction): a steady sound (a held tone, a hum)
  // has columns far flatter than speech, and dividing them by their own s.d. would blow their
  // residue up to speech-sized swings of the mouth.
  std::vector<double> stddev_floor;
  // Out of line (as FeatureSetOptions'), so the one definition is libvoxface's.
  NormalizationOptions();
  NormalizationOptions(const NormalizationOptions&);
  NormalizationOptions(NormalizationOptions&&) noexcept;
  NormalizationOptions& operator=(const NormalizationOptions&);
  NormalizationOptions& operator=(NormalizationOptions&&) noexcept;
  ~NormalizationOptions();
};

// Normalises x (T x D, rows = frames) in place; population statistics over its rows.
void NormalizeColumns(const NormalizationOptions& options, Eigen::MatrixXd* x);

// What column `c`, of s.d. `sd`, is divided by under variance normalisation: the s.d., or its
// floor where that is larger; 0 (not divided) below min_stddev. The one rule for the utterance
// and the running forms (running_normalizer.h).
double StddevDivisor(const NormalizationOptions& options, std::size_t c, double sd);

// `values` with exactly `rows` rows: the last row repeated, or the extra rows dropped (a frame
// count the audio gives one off the video's, or a warped signal's rounding).
Eigen::MatrixXd FitRows(const Eigen::MatrixXd& values, Eigen::Index rows);

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Called once before the first row with the value column names (not "frame"/"time").
  virtual void Begin(const std::vector<std::string>& columns) = 0;
  // Frame `index` (0-based, consecutive) centred at `time` seconds; values has one entry per
  // column, all finite.
  virtual void Row(std::int64_t index, double time, const double* values) = 0;
  // Called once after the last row.
  virtual void End() = 0;
};

// All rows in memory: values is T x D (one row per frame, src/core/glossary.h).
struct FeatureTable : FrameSink {
  std::vector<std::string> columns;
  std::vector<double> times;
  Eigen::MatrixXd values;

  // Index of a column by name; throws vox::Error if absent.
  int Column(const std::string& name) const;

  void Begin(const std::vector<std::string>& names) override;
  void Row(std::int64_t index, double time, const double* row) override;
  void End() override;
  // Room for `rows` rows from the next Begin (the caller knows how many will come).
  void Reserve(std::int64_t rows) { reserve_rows_ = rows; }

  // Declared here and defined in frame_sink.cpp, so the one definition of each is libvoxface's,
  // which libvoxface_train calls instead of compiling an inline copy of its own.
  FeatureTable();
  FeatureTable(const FeatureTable&);
  FeatureTable(FeatureTable&&) noexcept;
  FeatureTable& operator=(const FeatureTable&);
  FeatureTable& operator=(FeatureTable&&) noexcept;
  ~FeatureTable();
 private:
  // Rows go straight into `values`, whose row capacity doubles when full and is cut to the
  // rows written by End(); with Reserve(exact count) nothing is ever copied, so an hour's table
  // never stands in memory twice.
  std::int64_t reserve_rows_ = 0;
};

class NormalizingSink : public FrameSink {
 public:
  NormalizingSink(const NormalizationOptions& options, FrameSink* downstream)
      : options_(options), downstream_(downstream) {}
  void Begin(const std::vector<std::string>& columns) override;
  void Row(std::int64_t index, double time, const double* values) override;
  void End() override;

 private:
  NormalizationOptions options_;
  FrameSink* downstream_;
  FeatureTable table_;
};

// Forwards every row unchanged and keeps one column's values as they pass: the raw log energy
// in front of a NormalizingSink, which the controls read in its own units (silence vs speech).
class ColumnTap : public FrameSink {
 public:
  ColumnTap(std::string column, FrameSink* downstream) : column_(std::move(column)), downstream_(downstream) {}
  void Begin(const std::vector<std::string>& columns) override;
  void Row(std::int64_t index, double time, const double* values) override;
  void End() override { downstream_->End(); }
  // One value per row seen; empty when the rows have no such column.
  Eigen::VectorXd values() const;

 private:
  std::string column_;
  FrameSink* downstream_;
  std::ptrdiff_t index_ = -1;
  std::vector<double> values_;
};

}  // namespace vox::features
