// Flags made from an options table (voxface::OptionInfo, include/voxface/train.hpp): each
// described option with a flag becomes one, with the table's help and default, and is checked
// while parsing (a bad value is a usage error naming the flag). The values given are applied to
// the options object after parsing, so the table stays the one description of every option.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "voxface/train.hpp"

namespace vox::cli {

// What the user gave, by key, in command-line order.
using GivenOptions = std::vector<std::pair<std::string, std::string>>;

// `set` parses one value (throwing voxface::Error on a bad one); it is called on a scratch
// object while parsing and on the real one by Apply. `skip` leaves out keys the command does
// not offer.
template <typename Options>
void AddOptionFlags(CLI::App* app, const std::vector<voxface::OptionInfo>& table,
                    const std::shared_ptr<GivenOptions>& given, const std::vector<std::string>& skip = {}) {
  for (const voxface::OptionInfo& info : table) {
    if (info.flag.empty() || std::find(skip.begin(), skip.end(), info.key) != skip.end()) continue;
    const std::string key = info.key;
    if (info.is_boolean) {
      const std::string value = info.negated_flag ? "false" : "true";
      app->add_flag_callback(info.flag, [given, key, value] { given->emplace_back(key, value); }, info.help);
      continue;
    }
    CLI::Validator check(
        [key](std::string& text) {
          try {
            Options scratch;
            scratch.Set(key, text);
            return std::string();
          } catch (const std::exception& e) {
            return std::string(e.what());
          }
        },
        info.choices.empty() ? "" : "{" + CLI::detail::join(info.choices, ",") + "}", "");
    app->add_option_function<std::string>(
           info.flag, [given, key](const std::string& text) { given->emplace_back(key, text); }, info.help)
        ->default_str(info.default_value)
        ->check(check);
  }
}

template <typename Options>
void ApplyOptions(const GivenOptions& given, Options* options) {
  for (const auto& [key, value] : given) options->Set(key, value);
}

}  // namespace vox::cli
