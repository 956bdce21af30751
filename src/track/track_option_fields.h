// The tracking options described once (core/option_table.h): what `voxface track` and `voxface
// train` offer as flags, what a trained model records of its tracker, and docs/options.md. Each
// backend describes its own fields (track/NAME/tracker_NAME.cpp, with the helpers below); this
// table is `tracker` and theirs, joined.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/option_table.h"
#include "track/track_video.h"

namespace vox::track {

// In the order the CLI lists them; the provenance keys of the recorded ones are the names models
// have carried since each option appeared ("tracker", "track_passes", ...).
const std::vector<OptionField<TrackVideoOptions>>& TrackOptionFields();

// Helpers for the backends' tables. A path field, kept in the table as text and not recorded: a
// location on one machine, not a property of the model.
template <typename Options, typename Ref>
OptionField<Options> PathField(std::string key, std::string flag, std::string help, Ref ref) {
  OptionField<Options> f;
  f.key = std::move(key);
  f.flag = std::move(flag);
  f.help = std::move(help);
  f.get = [ref](const Options& o) { return nlohmann::json(std::string(ref(o))); };
  f.set = [ref](const nlohmann::json& j, Options& o) { ref(o) = j.get<std::string>(); };
  f.recorded = false;
  return f;
}

template <typename Options>
OptionField<Options> Unrecorded(OptionField<Options> f) {
  f.recorded = false;
  return f;
}

template <typename Options>
OptionField<Options> WithLegacy(OptionField<Options> f, nlohmann::json legacy) {
  f.legacy = std::move(legacy);
  return f;
}

}  // namespace vox::track
