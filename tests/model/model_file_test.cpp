#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "model/byte_io.h"
#include "model/model_reader.h"
#include "model/model_writer.h"

namespace vox::model {
namespace {

ModelWriter SampleWriter() {
  ModelWriter w;
  Eigen::MatrixXd m(2, 3);
  m << 1.5, -0.0, std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::max(), 1e-310, -3.25;
  w.Put("face.basis", m);
  w.Put("note", std::string("caf\xC3\xA9 \xE2\x9C\x93"));
  w.PutJson("options", nlohmann::json{{"states", 24}, {"fraction", 0.98}});
  w.PutBytes("image.png", {0x89, 'P', 'N', 'G', 0x00, 0xFF});
  w.PutInts("counts", {0, -1, std::numeric_limits<std::int64_t>::min(), 42});
  return w;
}

// Expects Parse to throw a one-line vox::Error containing `fragment` and the source name.
void ExpectRejected(const std::string& bytes, const std::string& fragment) {
  try {
    ModelReader::Parse(bytes, "m.vxf");
    ADD_FAILURE() << "accepted; expected: " << fragment;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("m.vxf"), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

// Rewrites the CRC trailer so that a deliberately edited header passes the checksum.
std::string Reseal(std::string bytes) {
  bytes.resize(bytes.size() - kTrailerBytes);
  AppendLe(bytes, Crc32(bytes));
  return bytes;
}

TEST(ModelFile, RoundTripsEveryTypeBitExactly) {
  const auto dir = std::filesystem::temp_directory_path() / "vox_model_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "rt.vxf";
  const ModelWriter w = SampleWriter();
  w.Save(path);
  const ModelReader r = ModelReader::Load(path);
  EXPECT_EQ(r.version(), kFormatVersion);
  EXPECT_EQ(r.Names(), (std::vector<std::string>{"face.basis", "note", "options", "image.png",
                                                  "counts"}));
  const Eigen::MatrixXd m = r.GetMatrix("face.basis");
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 3);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(m(0, 1)), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(m(0, 2), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(m(1, 1), 1e-310);
  EXPECT_EQ(m(1, 0), std::numeric_limits<double>::max());
  EXPECT_EQ(m(1, 2), -3.25);
  EXPECT_EQ(r.GetString("note"), "caf\xC3\xA9 \xE2\x9C\x93");
  EXPECT_EQ(r.GetJson("options")["states"], 24);
  EXPECT_EQ(r.GetBytes("image.png"), (std::vector<std::uint8_t>{0x89, 'P', 'N', 'G', 0, 0xFF}));
  EXPECT_EQ(r.GetInts("counts")[2], std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(r.GetInts("counts")[3], 42);
  EXPECT_EQ(ReadFile(path), w.Serialize());  // deterministic image
  std::filesystem::remove_all(dir);
}

TEST(ModelFile, EmptyMatrixAndNoSectionsRoundTrip) {
  ModelWriter w;
  EXPECT_EQ(ModelReader::Parse(w.Serialize(), "m.vxf").Names().size(), 0u);
  w.Put("empty", Eigen::MatrixXd(0, 5));
  const Eigen::MatrixXd m = ModelReader::Parse(w.Serialize(), "m.vxf").GetMatrix("empty");
  EXPECT_EQ(m.rows(), 0);
  EXPECT_EQ(m.cols(), 5);
}

TEST(ModelFile, WriterRejectsNanInfDuplicatesAndBadNames) {
  ModelWriter w;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 2);
  m(1, 0) = std::nan("");
  EXPECT_THROW(w.Put("a", m), Error);
  m(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(w.Put("a", m), Error);
  EXPECT_THROW(w.PutJson("j", nlohmann::json{{"x", std::nan("")}}), Error);
  EXPECT_THROW(w.Put("s", std::string("\xC3")), Error);  // truncated UTF-8
  EXPECT_THROW(w.PutInts("", {1}), Error);
  w.PutInts("x", {1});
  EXPECT_THROW(w.PutBytes("x", {1}), Error);
  EXPECT_EQ(w.size(), 1u);
}

TEST(ModelFile, MissingOrWrongTypeSectionNamesFileAndSection) {
  const ModelReader r = ModelReader::Parse(SampleWriter().Serialize(), "m.vxf");
  EXPECT_TRUE(r.Has("note"));
  EXPECT_FALSE(r.Has("nope"));
  try {
    r.GetMatrix("nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "m.vxf: section 'nope' missing");
  }
  try {
    r.GetMatrix("note");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "m.vxf: section 'note' is a UTF-8 string, expected an f64 matrix");
  }
  EXPECT_THROW(r.GetInts("image.png"), Error);
  EXPECT_THROW(r.GetJson("note"), Error);
}

TEST(ModelFile, RejectsEmptyWrongMagicAndWav) {
  ExpectRejected("", "empty file");
  ExpectRejected(std::string("RIFF\x24\0\0\0WAVEfmt ", 16) + std::string(40, '\0'), "wrong magic");
  ExpectRejected("VOXFACE", "truncated");
}

TEST(ModelFile, RejectsEveryTruncation) {
  const std::string image = SampleWriter().Serialize();
  for (std::size_t len = 1; len < image.size(); ++len) {
    SCOPED_TRACE(len);
    ExpectRejected(image.substr(0, len), "truncated");
  }
  ExpectRejected(image + "x", "trailing data");
}

TEST(ModelFile, RejectsAnyCorruptedByte) {
  const std::string image = SampleWriter().Serialize();
  // Every byte after the length field (and the CRC trailer itself) is covered by the checksum.
  for (std::size_t i = kHeaderBytes; i < image.size(); ++i) {
    std::string bad = image;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    SCOPED_TRACE(i);
    ExpectRejected(bad, "checksum mismatch");
  }
}

TEST(ModelFile, RejectsOtherVersion) {
  std::string image = SampleWriter().Serialize();
  image[8] = 2;
  ExpectRejected(Reseal(image), "version 2 is not supported");
}

TEST(ModelFile, RejectsAbsurdSizesWithoutAllocating) {
  ModelWriter w;
  w.Put("m", Eigen::MatrixXd::Ones(2, 2));
  const std::string image = w.Serialize();
  std::string many = image;
  many.replace(12, 4, std::string("\xFF\xFF\xFF\x7F", 4));  // 2^31 sections
  ExpectRejected(Reseal(many), "sections");
  // Section layout: name length at 24, name "m" at 28, type at 29, payload length at 30.
  std::string long_name = image;
  long_name.replace(24, 4, std::string("\xFF\xFF\xFF\xFF", 4));
  ExpectRejected(Reseal(long_name), "invalid name length");
  std::string payload = image;
  payload.replace(30, 8, std::string("\xFF\xFF\xFF\xFF\xFF\xFF\xFF\x7F", 8));
  ExpectRejected(Reseal(payload), "runs past the end");
  std::string shape = image;  // rows = 2^62: rows * cols * 8 would overflow
  shape.replace(38, 8, std::string("\0\0\0\0\0\0\0\x40", 8));
  ExpectRejected(Reseal(shape), "does not match");
  std::string tag = image;
  tag[29] = 9;
  ExpectRejected(Reseal(tag), "unknown section type 9");
}

TEST(ModelFile, RejectsNanSmuggledPastTheWriter) {
  ModelWriter w;
  w.Put("m", Eigen::MatrixXd::Ones(1, 1));
  std::string image = w.Serialize();
  const std::uint64_t nan_bits = std::bit_cast<std::uint64_t>(std::nan(""));
  std::string cell;
  AppendLe(cell, nan_bits);
  image.replace(54, 8, cell);  // 24 header + 4 + 1 + 1 + 8 + 16 shape
  ExpectRejected(Reseal(image), "NaN or Inf");
}

TEST(ModelFile, LoadNamesTheMissingFile) {
  // The message, not only the throw: a user must see which file is missing.
  try {
    ModelReader::Load("/nonexistent-dir-xyz/m.vxf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(DescribeException(e).find("/nonexistent-dir-xyz/m.vxf"), std::string::npos) << DescribeException(e);
  }
}

// fuzz_model: an empty matrix (0 rows) whose column count is above INT64_MAX passed the shape
// check (0 cells, 16 payload bytes) and became a negative Eigen size in GetMatrix.
TEST(ModelFile, EmptyMatrixWithAnAbsurdSideIsRejected) {
  ModelWriter w;
  w.Put("m", Eigen::MatrixXd(0, 3));
  std::string image = w.Serialize();
  // The payload of section "m" starts at 38: rows (u64) then cols (u64).
  image.replace(46, 8, std::string("~\xFF\xFF\xFF\xFF\xFF\xFF\xD7", 8));
  ExpectRejected(Reseal(image), "matrix shape 0 x 15564440312192434046 too large (at most 2147483647 a side)");
  image.replace(38, 16, std::string("\xFF\xFF\xFF\x7F\0\0\0\0\0\0\0\0\0\0\0\0", 16));  // INT32_MAX x 0
  EXPECT_EQ(ModelReader::Parse(Reseal(image), "m.vxf").GetMatrix("m").rows(), 2147483647);
  image.replace(38, 8, std::string("\0\0\0\x80\0\0\0\0", 8));  // 2^31 x 0
  ExpectRejected(Reseal(image), "too large");
}

}  // namespace
}  // namespace vox::model
