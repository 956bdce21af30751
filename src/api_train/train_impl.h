// What the training API's public types hold (include/voxface/train.hpp), and the option tables
// they read. Private to libvoxface_train.
#pragma once

#include <string>
#include <vector>

#include "core/option_table.h"
#include "pipeline/evaluate.h"
#include "pipeline/train.h"
#include "track/track_video.h"
#include "track/tracks.h"
#include "voxface/train.hpp"

namespace voxface {

struct TrackOptions::Impl {
  vox::track::TrackVideoOptions options;
  std::vector<std::string> given;  // the keys Set, for vox::track::CheckGivenOptions
};

struct TrainOptions::Impl {
  vox::pipeline::TrainModelOptions options;
  std::vector<std::string> given;
};

struct Tracks::Impl {
  vox::track::Tracks tracks;
};

struct Evaluation::Impl {
  vox::pipeline::EvaluationReport report;
};

namespace detail {

// A table's public description, its defaults as text (from a default-constructed `Options`).
template <typename Options>
std::vector<OptionInfo> DescribeTable(const std::vector<vox::OptionField<Options>>& table) {
  const Options defaults;
  std::vector<OptionInfo> out;
  for (const vox::OptionField<Options>& f : table) {
    const nlohmann::json value = f.get(defaults);
    const char* type = value.is_boolean()            ? "boolean"
                       : value.is_number_integer()   ? "integer"
                       : value.is_number()           ? "number"
                                                     : "text";
    out.push_back({f.key, f.flag, vox::OptionValueText(value), f.help, f.choices, value.is_boolean(),
                   f.negated_flag, f.recorded, type});
  }
  return out;
}

template <typename Options>
std::string GetOptionText(const std::vector<vox::OptionField<Options>>& table, const std::string& key,
                          const Options& options) {
  const vox::OptionField<Options>* f = vox::FindOptionField(table, key);
  if (f == nullptr) vox::FailUnknownOption(key);
  return vox::OptionValueText(f->get(options));
}

}  // namespace detail
}  // namespace voxface
