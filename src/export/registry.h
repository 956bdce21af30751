// The formats by name and by extension: the built-ins (export/builtin_formats.cpp lists them,
// one line each), then whatever is registered later — libvoxface_train's MP4 previews when it is
// loaded, an application's own through the public API (voxface::RegisterExporter). Process-wide
// and thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "export/format.h"

namespace vox::exporting {

// Adds a format, replacing one of the same name (case-insensitive).
void RegisterFormat(std::shared_ptr<const Format> format);

// Every name, sorted.
std::vector<std::string> FormatNames();

// By name ("json", case-insensitive), or else by the longest of the formats' extensions that
// `name_or_path` ends with ("x.controls.csv" is the controls, "x.csv" the points). Throws
// vox::Error "<name_or_path>: unknown output format '<ext>' (known: .json, ...)".
std::shared_ptr<const Format> FindFormat(const std::string& name_or_path);

// The built-in formats in their order (export/builtin_formats.cpp): what the registry starts with.
std::vector<std::shared_ptr<const Format>> BuiltinFormats();

}  // namespace vox::exporting
