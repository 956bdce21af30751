// Feature rows to CSV or JSON, streamed row by row. Both start with `frame` and `time`
// (seconds, the frame centre) and name every column; values are written with 9 significant
// digits (round-trips the float32 precision the HMM uses). A non-finite value is an error,
// never written (DEVELOPING.md: never print NaN).
//
// CSV:  frame,time,rasta_plp_0,...\n0,0,-0.65,...\n
// JSON: {"columns":["frame","time",...],"frame_rate":"25","sample_rate":16000,
//        "rows":[[0,0,-0.65,...],...]}
#pragma once

#include <ostream>
#include <string>

#include "features/frame_sink.h"

namespace vox::features {

enum class FeatureFormat { kCsv, kJson };

// From the output path's extension (.csv / .json, case-insensitive); throws vox::Error
// naming the path otherwise.
FeatureFormat FeatureFormatForPath(const std::string& path);

class FeatureWriter : public FrameSink {
 public:
  // frame_rate: "25", "30000/1001" or "analysis" (JSON metadata only); out outlives the writer.
  FeatureWriter(std::ostream* out, FeatureFormat format, std::string frame_rate, int sample_rate);
  void Begin(const std::vector<std::string>& columns) override;
  void Row(std::int64_t index, double time, const double* values) override;
  void End() override;

 private:
  std::ostream* out_;
  FeatureFormat format_;
  std::string frame_rate_;
  int sample_rate_;
  std::vector<std::string> columns_;
  std::string line_;
  bool first_row_ = true;
};

}  // namespace vox::features
