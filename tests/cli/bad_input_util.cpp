#include "cli/bad_input_util.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <boost/crc.hpp>

#include "common/shell_util.h"
#include "core/atomic_file.h"
#include "model/voxface_model.h"

namespace vox::testutil {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) out.push_back(part);
  return out;
}

void Put32(std::string& b, std::size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void Put64(std::string& b, std::size_t at, uint64_t v) { std::memcpy(b.data() + at, &v, 8); }

// A PCM16 WAV header for `frames` frames (the data may be shorter: truncation is the caller's).
std::string WavHeader(uint32_t rate, uint16_t channels, uint64_t frames) {
  std::string h(44, '\0');
  const uint64_t bytes = frames * channels * 2;
  std::memcpy(h.data(), "RIFF", 4);
  Put32(h, 4, static_cast<uint32_t>(std::min<uint64_t>(36 + bytes, 0xffffffffu)));
  std::memcpy(h.data() + 8, "WAVEfmt ", 8);
  Put32(h, 16, 16);
  const uint16_t pcm = 1, bits = 16, align = static_cast<uint16_t>(channels * 2);
  std::memcpy(h.data() + 20, &pcm, 2);
  std::memcpy(h.data() + 22, &channels, 2);
  Put32(h, 24, rate);
  Put32(h, 28, rate * align);
  std::memcpy(h.data() + 32, &align, 2);
  std::memcpy(h.data() + 34, &bits, 2);
  std::memcpy(h.data() + 36, "data", 4);
  Put32(h, 40, static_cast<uint32_t>(std::min<uint64_t>(bytes, 0xffffffffu)));
  return h;
}

void Write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// A vowel-like buzz, `seconds` long.
void Wav(const fs::path& p, uint32_t rate, uint16_t channels, double seconds) {
  const auto frames = static_cast<uint64_t>(seconds * rate);
  std::string b = WavHeader(rate, channels, frames);
  for (uint64_t i = 0; i < frames; ++i)
    for (uint16_t c = 0; c < channels; ++c) {
      const auto v = static_cast<int16_t>(5000 * std::sin(i * 2 * M_PI * 140.0 / std::max<uint32_t>(rate, 1)) *
                                          std::sin(i * 2 * M_PI * 3.0 / std::max<uint32_t>(rate, 1)));
      b.append(reinterpret_cast<const char*>(&v), 2);
    }
  Write(p, b);
}

std::string DefaultModelBytes() { return ReadFile(VOX_SOURCE_DIR "/models/default.vxf"); }

// The default model with the rows of its first f64 matrix section set to `rows`, CRC made right,
// so the reader gets past the checksum to the shape check (docs/model-format.md).
std::string ModelClaimingRows(uint64_t rows) {
  std::string b = DefaultModelBytes();
  std::size_t at = 24;
  while (at + 13 < b.size() - 4) {
    uint32_t name_length;
    std::memcpy(&name_length, b.data() + at, 4);
    const std::size_t tag = at + 4 + name_length;
    uint64_t length;
    std::memcpy(&length, b.data() + tag + 1, 8);
    if (b[tag] == 1) {  // f64 matrix: rows (u64), cols (u64), ...
      Put64(b, tag + 9, rows);
      break;
    }
    at = tag + 9 + length;
  }
  boost::crc_32_type crc;
  crc.process_bytes(b.data(), b.size() - 4);
  Put32(b, b.size() - 4, crc.checksum());
  return b;
}

// Points CSV in voxface's own layout (frame, time, NAME_x, NAME_y, NAME_conf) for the default
// model's points: `frames` rows, `bad` written into one cell of the middle row.
std::string TracksCsv(int frames, const std::string& bad) {
  const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  std::ostringstream s;
  s << "frame,time";
  for (const std::string& n : m.face_space.point_names()) s << ',' << n << "_x," << n << "_y," << n << "_conf";
  s << '\n';
  for (int t = 0; t < frames; ++t) {
    s << t << ',' << t / 25.0;
    for (Eigen::Index i = 0; i < m.reference_points.rows(); ++i) {
      const bool here = !bad.empty() && t == frames / 2 && i == 5;
      s << ',' << (here ? bad : std::to_string(m.reference_points(i, 0))) << ',' << m.reference_points(i, 1) << ",1";
    }
    s << '\n';
  }
  return s.str();
}

void Ffmpeg(const std::string& args, const fs::path& out) {
  const auto [rc, text] = Shell("ffmpeg -nostdin -loglevel error -y " + args + " '" + out.string() + "'");
  if (rc != 0) throw std::runtime_error("ffmpeg failed making " + out.string() + ": " + text);
}

}  // namespace

void MakeInput(const std::string& spec, const fs::path& dir) {
  const std::vector<std::string> f = Split(spec, ':');
  const std::string& kind = f.front();
  const fs::path out = dir / f.back();
  if (kind == "wav") {  // wav:RATE:CHANNELS:SECONDS:FILE
    Wav(out, static_cast<uint32_t>(std::stoul(f[1])), static_cast<uint16_t>(std::stoul(f[2])), std::stod(f[3]));
  } else if (kind == "wavclaims") {  // wavclaims:SECONDS:FILE — a header claiming SECONDS, sparse zeros
    const auto frames = static_cast<uint64_t>(std::stod(f[1]) * 16000);
    Write(out, WavHeader(16000, 1, frames));
    fs::resize_file(out, 44 + std::min<uint64_t>(frames * 2, 0xffffffffu - 36));
  } else if (kind == "empty") {
    Write(out, "");
  } else if (kind == "text") {
    Write(out, "this is not media, it is text\n");
  } else if (kind == "model") {
    Write(out, DefaultModelBytes());
  } else if (kind == "model-truncated") {
    const std::string b = DefaultModelBytes();
    Write(out, b.substr(0, b.size() / 2));
  } else if (kind == "model-flipped") {
    std::string b = DefaultModelBytes();
    b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x10);
    Write(out, b);
  } else if (kind == "model-huge") {
    Write(out, ModelClaimingRows(uint64_t{1} << 40));
  } else if (kind == "tracks") {  // tracks:FRAMES:BADCELL:FILE (BADCELL may be empty)
    Write(out, TracksCsv(std::stoi(f[1]), f[2]));
  } else if (kind == "json") {  // json:TEXT:FILE (TEXT with no colon)
    Write(out, f[1]);
  } else if (kind == "video") {  // video:SECONDS:FILE — test pattern with a tone
    Ffmpeg("-f lavfi -i testsrc=size=160x120:rate=25:duration=" + f[1] + " -f lavfi -i sine=frequency=220:duration=" +
               f[1] + " -c:v mpeg4 -c:a aac -shortest",
           out);
  } else if (kind == "video-corrupt") {  // 4 s of the default model's face, the middle third garbage
    const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
    const fs::path png = dir / "face.png";
    Write(png, std::string(m.reference_png.begin(), m.reference_png.end()));
    Ffmpeg("-loop 1 -t 4 -i '" + png.string() + "' -f lavfi -i sine=duration=4 -r 25 -c:v mpeg1video -q:v 4 -c:a mp2 "
           "-f mpeg -shortest",
           out);
    std::string b = ReadFile(out);
    for (std::size_t i = b.size() / 3; i < 2 * b.size() / 3; ++i) b[i] = static_cast<char>((i * 2654435761u) >> 13);
    Write(out, b);
  } else if (kind == "video-face-half") {  // the default model's face for 2 s, then 2 s of grey
    const model::VoxfaceModel m = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
    const fs::path png = dir / "face.png";
    Write(png, std::string(m.reference_png.begin(), m.reference_png.end()));
    Ffmpeg("-loop 1 -t 2 -i '" + png.string() + "' -f lavfi -i color=gray:size=360x288:rate=25:duration=2 "
           "-f lavfi -i sine=duration=4 -filter_complex '[0:v]fps=25,format=yuv420p[a];[1:v]format=yuv420p[b];"
           "[a][b]concat=n=2:v=1[v]' -map '[v]' -map 2:a -c:v mpeg4 -q:v 2 -c:a aac -shortest",
           out);
  } else if (kind == "video-wide") {  // one 17000 x 16 raw frame: past the frame-size limit
    Ffmpeg("-f lavfi -i color=size=17000x16:rate=25:duration=0.04 -c:v rawvideo -pix_fmt yuv420p -f nut", out);
  } else if (kind == "dir") {
    fs::create_directories(out);
  } else if (kind == "copy") {  // copy:EARLIER:FILE — an input made before under another name
    fs::copy_file(dir / f[1], out, fs::copy_options::overwrite_existing);
  } else {
    throw std::runtime_error("bad_inputs.tsv: unknown input kind '" + kind + "'");
  }
}

}  // namespace vox::testutil
