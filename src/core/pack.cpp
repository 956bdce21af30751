#include "core/pack.h"

#include <cstring>

#include "core/error.h"

namespace vox {

void Packer::Raw(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }

void Packer::Text(std::string_view s) {
  Int(static_cast<std::int64_t>(s.size()));
  out_.append(s);
}

void Packer::Strings(const std::vector<std::string>& v) {
  Int(static_cast<std::int64_t>(v.size()));
  for (const std::string& s : v) Text(s);
}

void Packer::Doubles(const std::vector<double>& v) {
  Int(static_cast<std::int64_t>(v.size()));
  Raw(v.data(), v.size() * sizeof(double));
}

void Packer::Ints(const std::vector<int>& v) {
  Int(static_cast<std::int64_t>(v.size()));
  Raw(v.data(), v.size() * sizeof(int));
}

void Packer::Matrix(const Eigen::MatrixXd& m) {
  Int(m.rows());
  Int(m.cols());
  Raw(m.data(), static_cast<size_t>(m.size()) * sizeof(double));
}

void Packer::Vector(const Eigen::VectorXd& v) {
  Int(v.size());
  Raw(v.data(), static_cast<size_t>(v.size()) * sizeof(double));
}

void Unpacker::Raw(void* p, size_t n) {
  if (n > in_.size() - pos_) Fail("{}: ends early ({} bytes, {} more needed)", what_, in_.size(), n);
  std::memcpy(p, in_.data() + pos_, n);
  pos_ += n;
}

size_t Unpacker::Count(size_t item_bytes) {
  const std::int64_t n = Int();
  if (n < 0 || (item_bytes > 0 && static_cast<std::uint64_t>(n) > (in_.size() - pos_) / item_bytes))
    Fail("{}: a length of {} does not fit the {} bytes left", what_, n, in_.size() - pos_);
  return static_cast<size_t>(n);
}

std::int64_t Unpacker::Int() {
  std::int64_t v = 0;
  Raw(&v, sizeof v);
  return v;
}

double Unpacker::Double() {
  double v = 0;
  Raw(&v, sizeof v);
  return v;
}

std::string Unpacker::Text() {
  std::string s(Count(1), '\0');
  Raw(s.data(), s.size());
  return s;
}

std::vector<std::string> Unpacker::Strings() {
  std::vector<std::string> v(Count(sizeof(std::int64_t)));
  for (std::string& s : v) s = Text();
  return v;
}

std::vector<double> Unpacker::Doubles() {
  std::vector<double> v(Count(sizeof(double)));
  Raw(v.data(), v.size() * sizeof(double));
  return v;
}

std::vector<int> Unpacker::Ints() {
  std::vector<int> v(Count(sizeof(int)));
  Raw(v.data(), v.size() * sizeof(int));
  return v;
}

Eigen::MatrixXd Unpacker::Matrix() {
  const std::int64_t rows = Int();
  const size_t cols = Count(0);
  if (rows < 0 || (cols > 0 && static_cast<std::uint64_t>(rows) > (in_.size() - pos_) / sizeof(double) / cols))
    Fail("{}: a {}x{} matrix does not fit the {} bytes left", what_, rows, cols, in_.size() - pos_);
  Eigen::MatrixXd m(rows, static_cast<Eigen::Index>(cols));
  Raw(m.data(), static_cast<size_t>(m.size()) * sizeof(double));
  return m;
}

Eigen::VectorXd Unpacker::Vector() {
  Eigen::VectorXd v(static_cast<Eigen::Index>(Count(sizeof(double))));
  Raw(v.data(), static_cast<size_t>(v.size()) * sizeof(double));
  return v;
}

void Unpacker::Finish() const {
  if (pos_ != in_.size()) Fail("{}: {} bytes left over after its last field", what_, in_.size() - pos_);
}

}  // namespace vox
