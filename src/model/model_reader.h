// Loads and validates a model file (docs/model-format.md) and hands out its sections by name.
// Every problem is one vox::Error line naming the file and the problem.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "model/model_file.h"

namespace vox::model {

class ModelReader {
 public:
  // Reads and checks the whole file: size, magic, version, length field, CRC-32, then every
  // section header against the bytes actually present (nothing is allocated beyond the file).
  static ModelReader Load(const std::filesystem::path& path);
  // Same checks on an in-memory image; `source` names it in error messages.
  static ModelReader Parse(std::string bytes, const std::string& source);

  bool Has(const std::string& name) const { return index_.count(name) != 0; }
  // Section names in file order.
  std::vector<std::string> Names() const;
  // The type of a present section; throws if missing.
  SectionType TypeOf(const std::string& name) const;

  // Typed getters: throw vox::Error "<file>: section '<name>' missing" or
  // "<file>: section '<name>' is <type>, expected <type>".
  Eigen::MatrixXd GetMatrix(const std::string& name) const;
  std::string GetString(const std::string& name) const;
  // A string section written by ModelWriter::PutLines, split at '\n' (empty: no lines).
  std::vector<std::string> GetLines(const std::string& name) const;
  nlohmann::json GetJson(const std::string& name) const;
  std::vector<std::uint8_t> GetBytes(const std::string& name) const;
  std::vector<std::int64_t> GetInts(const std::string& name) const;

  std::uint32_t version() const { return version_; }
  const std::string& source() const { return source_; }

 private:
  struct Entry {
    SectionType type;
    std::size_t offset;  // payload start in bytes_
    std::size_t length;  // payload length
  };
  std::string_view Payload(const std::string& name, SectionType expected) const;

  std::string source_;
  std::string bytes_;
  std::uint32_t version_ = 0;
  std::vector<std::string> order_;
  std::map<std::string, Entry> index_;
};

}  // namespace vox::model
