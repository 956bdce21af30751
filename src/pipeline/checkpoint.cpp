#include "pipeline/checkpoint.h"

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/log.h"
#include "core/pack.h"
#include "hmm/gaussian.h"
#include "pipeline/clip_pack.h"
#include "pipeline/train_option_fields.h"

namespace vox::pipeline {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[] = "voxface-checkpoint-1";

std::string Fingerprint(const std::vector<ClipInput>& inputs, const TrainModelOptions& options) {
  nlohmann::json recorded = nlohmann::json::object();
  for (const TrainOptionField& f : TrainOptionFields())
    if (f.recorded) recorded[f.key] = f.get(options);
  nlohmann::json clips = nlohmann::json::array();
  for (const ClipInput& in : inputs) {
    nlohmann::json c = {{"video", in.video}, {"tracks", in.tracks}, {"transcript", in.transcript}};
    for (const std::string& path : {in.video, in.tracks}) {
      std::error_code ec;
      if (path.empty()) continue;
      const auto size = fs::file_size(path, ec);
      const auto time = fs::last_write_time(path, ec);
      c["files"].push_back({path, ec ? -1 : static_cast<long long>(size),
                            ec ? 0 : static_cast<long long>(time.time_since_epoch().count())});
    }
    clips.push_back(c);
  }
  return nlohmann::json{{"software", std::string("voxface ") + VOX_VERSION}, {"options", recorded}, {"clips", clips}}
      .dump();
}

void PackModel(const hmm::GaussianHmm& m, Packer& p) {
  p.Vector(m.initial);
  p.Matrix(m.transition);
  p.Int(static_cast<std::int64_t>(m.outputs.size()));
  for (const hmm::Gaussian& g : m.outputs) hmm::PackGaussian(g, p);
}

hmm::GaussianHmm UnpackModel(Unpacker& u) {
  hmm::GaussianHmm m;
  m.initial = u.Vector();
  m.transition = u.Matrix();
  const std::int64_t n = u.Int();
  if (n < 1 || n > 100000) Fail("EM checkpoint: {} states", n);
  for (std::int64_t i = 0; i < n; ++i) m.outputs.push_back(hmm::UnpackGaussian(u));
  return m;
}

void PackRecord(const hmm::IterationRecord& r, Packer& p) {
  for (int v : {r.iteration, r.states, r.transitions, r.parameters_trimmed, r.parameter_trims_rejected,
                r.states_trimmed, r.states_unused_removed})
    p.Int(v);
  for (double v : {r.z, r.log_likelihood, r.log_posterior, r.log_posterior_before_trim}) p.Double(v);
}

hmm::IterationRecord UnpackRecord(Unpacker& u) {
  hmm::IterationRecord r;
  for (int* v : {&r.iteration, &r.states, &r.transitions, &r.parameters_trimmed, &r.parameter_trims_rejected,
                 &r.states_trimmed, &r.states_unused_removed})
    *v = static_cast<int>(u.Int());
  for (double* v : {&r.z, &r.log_likelihood, &r.log_posterior, &r.log_posterior_before_trim}) *v = u.Double();
  return r;
}

}  // namespace

TrainCheckpoint::TrainCheckpoint(std::string dir, const std::vector<ClipInput>& inputs,
                                 const TrainModelOptions& options, const Collective& ranks)
    : dir_(std::move(dir)), fingerprint_(Fingerprint(inputs, options)), ranks_(ranks) {
  if (!ranks_.root()) return;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) Fail("--checkpoint {}: cannot make the folder ({})", dir_, ec.message());
}

std::optional<std::string> TrainCheckpoint::Read(const std::string& name) const {
  // Rank 0 reads, every rank gets its bytes: "0" for no file, "1" and the body for one.
  std::string message;
  if (ranks_.root()) {
    const fs::path path = fs::path(dir_) / name;
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      message = "0";
    } else {
      const std::string bytes = ReadFile(path);
      Unpacker u(bytes, path.string());
      std::string magic, print;
      try {
        magic = u.Text();
        print = u.Text();
      } catch (const Error&) {
        magic.clear();
      }
      if (magic != kMagic)
        message = "E" + fmt::format("--checkpoint: {} is not a voxface checkpoint; remove it", path.string());
      else if (print != fingerprint_)
        message = "E" + fmt::format("--checkpoint {}: it holds another job (other clips, options or voxface build); "
                                    "remove it or give another folder", dir_);
      else
        message = "1" + std::string(u.Rest());
    }
  }
  message = ranks_.Broadcast(message, 0);
  if (message[0] == 'E') throw Error(message.substr(1));
  if (message[0] == '0') return std::nullopt;
  return message.substr(1);
}

void TrainCheckpoint::Write(const std::string& name, const std::string& body) const {
  if (!ranks_.root()) return;
  Packer head;
  head.Text(kMagic);
  head.Text(fingerprint_);
  WriteFileAtomically(fs::path(dir_) / name, head.bytes() + body);
}

std::optional<std::vector<ClipData>> TrainCheckpoint::LoadClips() const {
  const std::optional<std::string> body = Read("clips.bin");
  if (!body) return std::nullopt;
  return WithContext("--checkpoint " + dir_ + ": clips.bin", [&] {
    Unpacker u(*body, "clips.bin");
    std::vector<ClipData> clips;
    const std::int64_t n = u.Int();
    for (std::int64_t i = 0; i < n; ++i) clips.push_back(UnpackClip(u.Text(), "clip"));
    u.Finish();
    return clips;
  });
}

void TrainCheckpoint::SaveClips(const std::vector<ClipData>& clips) const {
  if (!ranks_.root()) return;
  Packer p;
  p.Int(static_cast<std::int64_t>(clips.size()));
  for (const ClipData& c : clips) p.Text(PackClip(c));
  Write("clips.bin", p.bytes());
}

std::optional<hmm::EmState> TrainCheckpoint::Resume() {
  const std::optional<std::string> body = Read("em.bin");
  if (!body) return std::nullopt;
  return WithContext("--checkpoint " + dir_ + ": em.bin", [&] {
    Unpacker u(*body, "em.bin");
    hmm::EmState s;
    s.next_iteration = static_cast<int>(u.Int());
    s.model = UnpackModel(u);
    const std::int64_t n = u.Int();
    if (n < 0 || n > 1000000) Fail("{} iterations recorded", n);
    for (std::int64_t i = 0; i < n; ++i) s.history.push_back(UnpackRecord(u));
    u.Finish();
    LogInfo("train: resuming EM at iteration {} from {}", s.next_iteration, dir_);
    return s;
  });
}

void TrainCheckpoint::Save(const hmm::EmState& s) {
  if (!ranks_.root()) return;
  Packer p;
  p.Int(s.next_iteration);
  PackModel(s.model, p);
  p.Int(static_cast<std::int64_t>(s.history.size()));
  for (const hmm::IterationRecord& r : s.history) PackRecord(r, p);
  Write("em.bin", p.bytes());
}

}  // namespace vox::pipeline
