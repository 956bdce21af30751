// A transcript for the phonetic stream (phone_posteriors.h): what the speech says, turned into
// the JSGF grammar that forces pocketsphinx's decode through its words' pronunciations in order.
//
//   const std::string g = phonetic::AlignmentGrammar(phonetic::TranscriptWords("Bin blue at F two now"));
#pragma once

#include <string>
#include <vector>

namespace vox::phonetic {

// What the speech says, when known (lipsync --dialogFile, animate --transcript): the decode is
// then constrained to these words' pronunciations in order (forced alignment), which sharpens
// the posteriors. Empty: the free phone loop.
struct Transcript {
  std::string text;
};

// The words of `text` (letters, digits and apostrophes; lower-cased), in order.
std::vector<std::string> TranscriptWords(const std::string& text);

// The JSGF grammar that forces `words` in order: each word's pronunciations from pocketsphinx's
// cmudict (alternatives in parentheses), a word the dictionary lacks as one or more free phones.
// `unknown` (optional) receives those words.
std::string AlignmentGrammar(const std::vector<std::string>& words, std::vector<std::string>* unknown = nullptr);

}  // namespace vox::phonetic
