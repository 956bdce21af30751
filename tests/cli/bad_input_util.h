// The inputs of the bad-input corpus (bad_inputs.tsv), made at test time in a scratch folder by
// the project's own code, the ffmpeg CLI and byte edits, so nothing opaque is committed.
// Each maker is named in the corpus as KIND[:ARG...]:FILE (e.g. "wav:1:1:1:one-hertz.wav").
#pragma once

#include <filesystem>
#include <string>

namespace vox::testutil {

// Makes `spec` inside `dir`; throws std::runtime_error naming an unknown kind.
void MakeInput(const std::string& spec, const std::filesystem::path& dir);

}  // namespace vox::testutil
