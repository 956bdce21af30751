// Options described once. An options struct's table lists, per field: its key (the name a
// model's provenance records it under), its command-line flag, a help text that says why the
// default is what it is, and how to read and write the field. The CLI makes its flags from the
// table, the provenance is written and read through it, and docs/options.md is generated from
// it (a test keeps the page in step), so a field added to a table reaches all three.
//
// Values travel as JSON (the provenance's own form); text from a command line or a Python
// keyword is parsed by the type of the field's default (ParseOptionText).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace vox {

template <typename Options>
struct OptionField {
  std::string key;
  std::string flag;  // "--states"; empty: set through the API only
  std::string help;
  std::function<nlohmann::json(const Options&)> get;
  std::function<void(const nlohmann::json&, Options&)> set;  // throws on a wrong type or value
  // Allowed values of an enumerated field (empty: any value of the type).
  std::vector<std::string> choices;
  // Recorded in a trained model's provenance (false: how the work runs, not what it computes,
  // e.g. thread counts and file locations).
  bool recorded = true;
  // What a model trained before the field existed implies (empty: the key is required).
  std::optional<nlohmann::json> legacy;
  // A boolean whose flag turns it off (`--no-smooth` for smooth = true).
  bool negated_flag = false;
};

// A plain field: `ref` maps the options to the member (nested members included).
template <typename Options, typename Ref>
OptionField<Options> PlainField(std::string key, std::string flag, std::string help, Ref ref) {
  using T = std::decay_t<decltype(ref(std::declval<Options&>()))>;
  OptionField<Options> f;
  f.key = std::move(key);
  f.flag = std::move(flag);
  f.help = std::move(help);
  f.get = [ref](const Options& o) { return nlohmann::json(ref(o)); };
  f.set = [ref](const nlohmann::json& j, Options& o) { ref(o) = j.get<T>(); };
  return f;
}

// An enumerated field, stored by name; `parse` throws on a name it does not know.
template <typename Options, typename Ref, typename Name, typename Parse>
OptionField<Options> NamedField(std::string key, std::string flag, std::string help, Ref ref, Name name,
                                Parse parse, std::vector<std::string> choices) {
  OptionField<Options> f;
  f.key = std::move(key);
  f.flag = std::move(flag);
  f.help = std::move(help);
  f.get = [ref, name](const Options& o) { return nlohmann::json(name(ref(o))); };
  f.set = [ref, parse](const nlohmann::json& j, Options& o) { ref(o) = parse(j.get<std::string>()); };
  f.choices = std::move(choices);
  return f;
}

// A field of an inner options struct as a field of the outer one that holds it (`ref` maps
// outer to inner), keeping its description.
template <typename Outer, typename Inner, typename Ref>
OptionField<Outer> LiftField(const OptionField<Inner>& inner, Ref ref) {
  OptionField<Outer> f;
  f.key = inner.key;
  f.flag = inner.flag;
  f.help = inner.help;
  f.get = [get = inner.get, ref](const Outer& o) { return get(ref(o)); };
  f.set = [set = inner.set, ref](const nlohmann::json& j, Outer& o) { set(j, ref(o)); };
  f.choices = inner.choices;
  f.recorded = inner.recorded;
  f.legacy = inner.legacy;
  f.negated_flag = inner.negated_flag;
  return f;
}

// Text as a value of the type `like` has (boolean: true/false/yes/no/on/off/1/0; integer and
// number: the whole text must parse; string: as given). Throws vox::Error naming `key`.
nlohmann::json ParseOptionText(const std::string& key, const std::string& text, const nlohmann::json& like,
                               const std::vector<std::string>& choices);

// A value as text the way a user types it (strings unquoted, numbers as JSON prints them).
std::string OptionValueText(const nlohmann::json& value);

// Sets field `key` of `options` from text; throws vox::Error for an unknown key or a bad value.
template <typename Options>
void SetOptionText(const std::vector<OptionField<Options>>& table, const std::string& key,
                   const std::string& text, Options& options);

// The field called `key`, or nullptr.
template <typename Options>
const OptionField<Options>* FindOptionField(const std::vector<OptionField<Options>>& table,
                                            const std::string& key) {
  for (const OptionField<Options>& f : table)
    if (f.key == key) return &f;
  return nullptr;
}

[[noreturn]] void FailUnknownOption(const std::string& key);
[[noreturn]] void FailOptionValue(const std::string& key, const std::string& text, const std::string& why);

template <typename Options>
void SetOptionText(const std::vector<OptionField<Options>>& table, const std::string& key,
                   const std::string& text, Options& options) {
  const OptionField<Options>* f = FindOptionField(table, key);
  if (f == nullptr) FailUnknownOption(key);
  const nlohmann::json value = ParseOptionText(key, text, f->get(options), f->choices);
  try {
    f->set(value, options);
  } catch (const std::exception& e) {
    FailOptionValue(key, text, e.what());
  }
}

}  // namespace vox
