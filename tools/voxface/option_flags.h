// Flags made from an options table (voxface::OptionInfo, include/voxface/train.hpp): each
// described option with a flag becomes one, with the table's help, type and default. A value of
// the wrong type is refused while parsing; once the whole line is parsed, CheckGivenOptions
// applies every value and runs the options' own Validate, so a value out of range, or an option
// the chosen tracker would ignore, is a usage error naming the flag (exit 2) before any work.
// The values are applied to the real options object after parsing, so the table stays the one
// description of every option.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "voxface/train.hpp"

namespace vox::cli {

// What the user gave, by key, in command-line order.
using GivenOptions = std::vector<std::pair<std::string, std::string>>;

// What `--help` shows for a value: INT, FLOAT, TEXT, or the choices.
inline std::string TypeName(const voxface::OptionInfo& info) {
  if (!info.choices.empty()) return "{" + CLI::detail::join(info.choices, ",") + "}";
  if (info.type == "integer") return "INT";
  if (info.type == "number") return "FLOAT";
  return "TEXT";
}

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
      // The table's help says what the option does when on; a --no- flag turns it off.
      const std::string help = info.negated_flag ? "Turn off (on by default): " + info.help : info.help;
      app->add_flag_callback(info.flag, [given, key, value] { given->emplace_back(key, value); }, help);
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
        "", "");
    app->add_option_function<std::string>(
           info.flag, [given, key](const std::string& text) { given->emplace_back(key, text); }, info.help)
        ->type_name(TypeName(info))
        ->default_str(info.default_value)
        ->check(check);
  }
}

template <typename Options>
void ApplyOptions(const GivenOptions& given, Options* options) {
  for (const auto& [key, value] : given) options->Set(key, value);
}

// Validates the options the user gave, as a usage error (CLI::ValidationError) that names the
// flag: the first value that fails on its own (with the same tracker, whose choice decides which
// options apply), or else the combination, in the library's words. Call from the command's
// parse_complete_callback.
template <typename Options>
void CheckGivenOptions(const GivenOptions& given, const std::vector<voxface::OptionInfo>& table) {
  const auto flag_of = [&](const std::string& key) {
    for (const voxface::OptionInfo& info : table)
      if (info.key == key) return info.flag;
    return key;
  };
  const bool has_tracker =
      std::any_of(table.begin(), table.end(), [](const voxface::OptionInfo& i) { return i.key == "tracker"; });
  Options all;
  try {
    ApplyOptions(given, &all);
    all.Validate();
  } catch (const std::exception& e) {
    for (const auto& [key, value] : given) {
      try {
        Options one;
        if (has_tracker && key != "tracker") one.Set("tracker", all.Get("tracker"));
        one.Set(key, value);
        one.Validate();
      } catch (const std::exception& single) {
        throw CLI::ValidationError(flag_of(key), single.what());
      }
    }
    throw CLI::ValidationError(e.what());
  }
  // An option the chosen tracker does not run would change nothing: refused, not ignored.
  const std::vector<std::string> ignored = all.IgnoredOptions();
  if (!ignored.empty()) throw CLI::ValidationError(ignored.front());  // it starts with the flag
}

// A check for one field of an options struct, for flags not made from a table: `value` is the
// flag's text converted to the field's type, set on `base` and checked by `check` (a library
// function that throws voxface::UsageError naming the range), so the flag's range is stated once,
// in the library.
template <typename Options, typename T, typename Check>
CLI::Validator FieldCheck(Options base, T Options::*field, Check check) {
  return CLI::Validator(
      [base, field, check](std::string& text) -> std::string {
        T value{};
        if (!CLI::detail::lexical_cast(text, value)) return "";  // CLI11 reports a value of the wrong type
        Options options = base;
        options.*field = value;
        try {
          check(options);
        } catch (const std::exception& e) {
          return e.what();
        }
        return "";
      },
      "");
}

}  // namespace vox::cli
