// Bytes in, bytes out: what one process hands another (core/collective.h) or a checkpoint keeps on
// disk. Native byte order and IEEE-754 bit patterns, so a value read back is the value written,
// bit for bit (signed zeros, denormals, NaN payloads): the ranks of one job run one build on one
// kind of machine. Not a file format for other programs: models have their own (model/).
//
//   Packer p;  p.Int(3);  p.Matrix(m);  p.Strings(names);
//   Unpacker u(p.bytes(), "checkpoint");  int n = u.Int();  Eigen::MatrixXd m = u.Matrix();
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace vox {

class Packer {
 public:
  void Int(std::int64_t v) { Raw(&v, sizeof v); }
  void Double(double v) { Raw(&v, sizeof v); }
  void Text(std::string_view s);
  void Strings(const std::vector<std::string>& v);
  void Doubles(const std::vector<double>& v);
  void Ints(const std::vector<int>& v);
  void Matrix(const Eigen::MatrixXd& m);  // rows, cols, then column-major values
  void Vector(const Eigen::VectorXd& v);
  const std::string& bytes() const { return out_; }
  std::string Take() { return std::move(out_); }

 private:
  void Raw(const void* p, size_t n);
  std::string out_;
};

// Reads what a Packer wrote, in the same order. Any read past the end, or a size no buffer of
// this length could hold, throws vox::Error naming `what` (a damaged checkpoint says so).
class Unpacker {
 public:
  Unpacker(std::string_view bytes, std::string what) : in_(bytes), what_(std::move(what)) {}
  std::int64_t Int();
  double Double();
  std::string Text();
  std::vector<std::string> Strings();
  std::vector<double> Doubles();
  std::vector<int> Ints();
  Eigen::MatrixXd Matrix();
  Eigen::VectorXd Vector();
  bool done() const { return pos_ == in_.size(); }
  // The bytes not read yet (all of them are read by this).
  std::string_view Rest() {
    const std::string_view rest = in_.substr(pos_);
    pos_ = in_.size();
    return rest;
  }
  // Throws unless every byte was read (a buffer of another layout).
  void Finish() const;

 private:
  void Raw(void* p, size_t n);
  size_t Count(size_t item_bytes);  // a length, checked against the bytes left
  std::string_view in_;
  std::string what_;
  size_t pos_ = 0;
};

}  // namespace vox
