#include "core/option_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "core/file_format.h"

namespace vox {

void FailUnknownOption(const std::string& key) { FailOption("unknown option '{}'", key); }

void FailOptionValue(const std::string& key, const std::string& text, const std::string& why) {
  FailOption("option '{}': '{}' is not valid: {}", key, text, why);
}

nlohmann::json ParseOptionText(const std::string& key, const std::string& text, const nlohmann::json& like,
                               const std::vector<std::string>& choices) {
  if (!choices.empty() && std::find(choices.begin(), choices.end(), text) == choices.end()) {
    std::string list;
    for (const std::string& c : choices) {
      if (!list.empty()) list += ", ";
      list += c;
    }
    FailOptionValue(key, text, "expected one of " + list);
  }
  if (like.is_boolean()) {
    const std::string t = ToLower(text);
    if (t == "true" || t == "yes" || t == "on" || t == "1") return true;
    if (t == "false" || t == "no" || t == "off" || t == "0") return false;
    FailOptionValue(key, text, "expected true or false");
  }
  if (like.is_number_integer()) {
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE) FailOptionValue(key, text, "expected an integer");
    if (like.is_number_unsigned() && v < 0) FailOptionValue(key, text, "expected a non-negative integer");
    return like.is_number_unsigned() ? nlohmann::json(static_cast<unsigned long long>(v)) : nlohmann::json(v);
  }
  if (like.is_number()) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      FailOptionValue(key, text, "expected a finite number");
    return v;
  }
  return text;
}

std::string OptionValueText(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

}  // namespace vox
