#include "features/feature_config_json.h"

#include <cmath>

#include "core/error.h"

namespace vox::features {

nlohmann::json FeatureConfigToJson(const FeaturePipelineOptions& o) {
  nlohmann::json groups = nlohmann::json::array();
  for (FeatureGroup g : o.features.groups) groups.push_back(FeatureGroupName(g));
  nlohmann::json j = {{"groups", groups},
                      {"lpc_order", o.features.lpc.order},
                      {"deltas", o.deltas},
                      {"normalize", o.normalize},
                      {"normalize_mean", o.normalization.mean},
                      {"normalize_variance", o.normalization.variance}};
  // Only when set, so models without it keep their bytes.
  if (!o.normalization.stddev_floor.empty()) j["normalize_stddev_floor"] = o.normalization.stddev_floor;
  if (o.phonetic) j["phonetic"] = true;
  if (o.features.noise.enabled) {
    const NoiseSuppressionOptions& n = o.features.noise;
    j["noise_suppression"] = {{"window_s", n.window_s}, {"smoothing", n.smoothing},
                              {"subtraction", n.subtraction}, {"floor", n.floor}};
  }
  return j;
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
    if (j.contains("normalize_stddev_floor")) {
      const nlohmann::json& f = j.at("normalize_stddev_floor");
      if (!f.is_array()) Fail("'normalize_stddev_floor' must be a list of numbers");
      for (const nlohmann::json& v : f) {
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0)
          Fail("'normalize_stddev_floor' must hold finite numbers >= 0");
        o.normalization.stddev_floor.push_back(v.get<double>());
      }
    }
    if (j.contains("phonetic")) {
      if (!j.at("phonetic").is_boolean()) Fail("'phonetic' must be true or false");
      o.phonetic = j.at("phonetic").get<bool>();
    }
    if (j.contains("noise_suppression")) {
      const nlohmann::json& n = j.at("noise_suppression");
      if (!n.is_object()) Fail("'noise_suppression' must be an object");
      NoiseSuppressionOptions& ns = o.features.noise;
      ns.enabled = true;
      for (auto [key, field] : {std::pair{"window_s", &ns.window_s}, {"smoothing", &ns.smoothing},
                                {"subtraction", &ns.subtraction}, {"floor", &ns.floor}}) {
        if (!n.contains(key) || !n.at(key).is_number())
          Fail("'noise_suppression' needs a number '{}'", key);
        *field = n.at(key).get<double>();
      }
    }
    o.Validate();
    return o;
  });
}

}  // namespace vox::features
