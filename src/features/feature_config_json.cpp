#include "features/feature_config_json.h"

#include "core/error.h"

namespace vox::features {

nlohmann::json FeatureConfigToJson(const FeaturePipelineOptions& o) {
  nlohmann::json groups = nlohmann::json::array();
  for (FeatureGroup g : o.features.groups) groups.push_back(FeatureGroupName(g));
  return {{"groups", groups},
          {"lpc_order", o.features.lpc.order},
          {"deltas", o.deltas},
          {"normalize", o.normalize},
          {"normalize_mean", o.normalization.mean},
          {"normalize_variance", o.normalization.variance}};
}

FeaturePipelineOptions FeatureConfigFromJson(const nlohmann::json& j) {
  return WithContext("feature configuration", [&] {
    if (!j.is_object()) Fail("not a JSON object");
    auto need = [&](const char* key) -> const nlohmann::json& {
      if (!j.contains(key)) Fail("missing '{}'", key);
      return j.at(key);
    };
    FeaturePipelineOptions o;
    std::string list;
    for (const auto& g : need("groups")) {
      if (!g.is_string()) Fail("'groups' must hold names");
      if (!list.empty()) list += ',';
      list += g.get<std::string>();
    }
    o.features.groups = ParseFeatureGroups(list);
    if (!need("lpc_order").is_number_integer()) Fail("'lpc_order' must be an integer");
    o.features.lpc.order = need("lpc_order").get<int>();
    for (const char* key : {"deltas", "normalize", "normalize_mean", "normalize_variance"})
      if (!need(key).is_boolean()) Fail("'{}' must be true or false", key);
    o.deltas = j.at("deltas").get<bool>();
    o.normalize = j.at("normalize").get<bool>();
    o.normalization.mean = j.at("normalize_mean").get<bool>();
    o.normalization.variance = j.at("normalize_variance").get<bool>();
    o.Validate();
    return o;
  });
}

}  // namespace vox::features
