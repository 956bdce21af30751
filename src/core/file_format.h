// The one rule for choosing a file's format from its name, for every writer (motion, tracks,
// features, the public API's exporters) and for sniffing inputs: the extension after the last
// dot, compared case-insensitively ("OUT.JSON" is JSON everywhere, not in some commands only).
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

namespace vox {

// `s` in lower case (ASCII), as names and extensions are compared.
std::string ToLower(std::string s);

// The extension of `path` in lower case with its dot (".json"); "" when it has none.
std::string LowerExtension(const std::filesystem::path& path);

// The index in `extensions` (lower case, with dots) of `path`'s extension. Throws vox::Error
// "<path>: unknown output format '<ext>' (use .csv or .json)" when it is none of them.
int ChooseFormat(const std::filesystem::path& path, std::initializer_list<std::string_view> extensions);

}  // namespace vox
