// Builds a model file in memory, section by section, and saves it atomically
// (docs/model-format.md). Sections keep the order in which they were put.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "model/model_file.h"

namespace vox::model {

class ModelWriter {
 public:
  // Each Put throws vox::Error naming the section if the name is empty, longer than
  // kMaxNameBytes, not UTF-8 or already used, or if the value is unfit (below).
  // A matrix must be finite: a NaN or Inf in a model would poison every later computation.
  void Put(const std::string& name, const Eigen::MatrixXd& matrix);
  // Text must be valid UTF-8.
  void Put(const std::string& name, const std::string& text);
  // Stored as its compact dump(); must not hold NaN/Inf numbers (JSON cannot express them).
  void PutJson(const std::string& name, const nlohmann::json& value);
  void PutBytes(const std::string& name, const std::vector<std::uint8_t>& bytes);
  void PutInts(const std::string& name, const std::vector<std::int64_t>& values);
  // A list of names as one string section, joined by '\n'; a name holding '\n' is refused.
  void PutLines(const std::string& name, const std::vector<std::string>& lines);

  // The complete file image: header, sections, CRC-32 trailer.
  std::string Serialize() const;
  // Writes Serialize() to `path` through vox::AtomicFile, so a failed save never leaves a
  // half-written model behind.
  void Save(const std::filesystem::path& path) const;

  std::size_t size() const { return sections_.size(); }

 private:
  struct Section {
    std::string name;
    SectionType type;
    std::string payload;
  };
  void Add(const std::string& name, SectionType type, std::string payload);

  std::vector<Section> sections_;
};

}  // namespace vox::model
