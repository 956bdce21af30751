// The flags for another voice than the model's (docs/animate.md "Another voice"), shared by
// `animate` and `lipsync`: --warp A scales the voice's frequencies before analysis, --adapt
// chooses A from the input's pitch against the model's speaker's.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "option_flags.h"
#include "voxface/voxface.hpp"

namespace vox::cli {

inline void AddVoiceFlags(CLI::App* app, voxface::AnimateOptions* options) {
  app->add_option("--warp", options->warp,
                  "Scale every frequency of the voice by this before analysis (vocal-tract-length "
                  "normalisation; below 1 for a higher voice than the model's speaker)")
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::warp, voxface::CheckAnimateOptions))
      ->capture_default_str();
  app->add_flag("--adapt", options->adapt,
                "Adapt to the input's voice from its first minute: the warp from its pitch against the model's "
                "speaker's (VTLN), then a feature transform by likelihood (fMLLR; inputs of 2 s or more)")
      ->excludes("--warp");
  app->add_flag("!--no-phonetic", options->phonetic,
                "Leave out the model's phonetic stream (pocketsphinx's phone posteriors; train --phonetic): "
                "~20x faster, follows other voices less well");
  app->add_option("--phonetic-weight", options->phonetic_weight,
                  "The phonetic stream's weight against the acoustic features (0-1; the stream exponent of "
                  "multi-stream HMMs)")
      ->check(FieldCheck(voxface::AnimateOptions{}, &voxface::AnimateOptions::phonetic_weight,
                         voxface::CheckAnimateOptions))
      ->capture_default_str()
      ->excludes("--no-phonetic");
}

// The text of a transcript file (animate --transcript, lipsync --dialogFile), for the phonetic
// stream's alignment. Throws naming the file when it cannot be read or holds no words.
inline std::string ReadTranscript(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw voxface::Error(path + ": cannot read the transcript");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  if (s.find_first_not_of(" \t\r\n") == std::string::npos) throw voxface::Error(path + ": the transcript is empty");
  return s;
}

}  // namespace vox::cli
