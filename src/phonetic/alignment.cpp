// Transcripts as alignment grammars (alignment.h).
#include "phonetic/alignment.h"

#include <cctype>
#include <fstream>
#include <unordered_map>

#include "core/error.h"
#include "phonetic/phone_posteriors.h"

namespace vox::phonetic {

namespace {

// cmudict's pronunciations of `words` (each its own and its alternatives "word(2)", ...).
std::unordered_map<std::string, std::vector<std::string>> Pronunciations(const std::vector<std::string>& words) {
  std::unordered_map<std::string, std::vector<std::string>> out;
  for (const std::string& w : words) out.emplace(w, std::vector<std::string>{});
  const std::string path = ModelRoot() + "/en-us/cmudict-en-us.dict";
  std::ifstream in(path);
  if (!in) Fail("{}: cannot read pocketsphinx's dictionary (Debian package pocketsphinx-en-us)", path);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) continue;
    std::string head = line.substr(0, space);
    if (const std::size_t paren = head.find('('); paren != std::string::npos) head.resize(paren);
    const auto it = out.find(head);
    if (it != out.end()) it->second.push_back(line.substr(space + 1));
  }
  return out;
}

}  // namespace

std::vector<std::string> TranscriptWords(const std::string& text) {
  std::vector<std::string> words;
  std::string w;
  for (const char ch : text + " ") {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '\'') w += static_cast<char>(std::tolower(c));
    else if (!w.empty()) words.push_back(std::move(w)), w.clear();
  }
  return words;
}

std::string AlignmentGrammar(const std::vector<std::string>& words, std::vector<std::string>* unknown) {
  const auto prons = Pronunciations(words);
  std::string any;
  for (const std::string& p : Phones()) any += (any.empty() ? "" : " | ") + p;
  std::string body;
  for (const std::string& w : words) {
    const std::vector<std::string>& alts = prons.at(w);
    if (alts.empty()) {
      if (unknown) unknown->push_back(w);
      body += " <any>+";
      continue;
    }
    body += " (";
    for (std::size_t i = 0; i < alts.size(); ++i) body += (i ? " | " : " ") + alts[i];
    body += " )";
  }
  // Silences and noises between the words are pocketsphinx's fillers, which its grammar search
  // inserts at every state.
  return "#JSGF V1.0;\ngrammar align;\n<any> = " + any + ";\npublic <utterance> =" + body + ";\n";
}

}  // namespace vox::phonetic
