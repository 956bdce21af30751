// Phone-loop lattice posteriors from pocketsphinx (phone_posteriors.h).
#include "phonetic/phone_posteriors.h"

#include <pocketsphinx.h>
#include <sphinxbase/fsg_model.h>
#include <sphinxbase/jsgf.h>
#include <sphinxbase/logmath.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <thread>
#include <unordered_map>
#include <utility>

#include "core/error.h"
#include "core/log.h"

#ifndef VOX_POCKETSPHINX_MODELDIR
#define VOX_POCKETSPHINX_MODELDIR "/usr/share/pocketsphinx/model"
#endif

namespace vox::phonetic {
namespace {

// The CMU phone set of pocketsphinx-en-us (cmudict-en-us.dict), each with its viseme class:
// the Oculus / MPEG-4 grouping by what the lips, teeth and tongue show.
struct PhoneClass {
  const char* phone;
  int cls;
};
constexpr PhoneClass kPhones[] = {
    {"P", 1},   {"B", 1},   {"M", 1},                                          // PP
    {"F", 2},   {"V", 2},                                                      // FF
    {"TH", 3},  {"DH", 3},                                                     // TH
    {"T", 4},   {"D", 4},                                                      // DD
    {"K", 5},   {"G", 5},   {"NG", 5},  {"HH", 5},                             // kk
    {"CH", 6},  {"JH", 6},  {"SH", 6},  {"ZH", 6},                             // CH
    {"S", 7},   {"Z", 7},                                                      // SS
    {"N", 8},   {"L", 8},                                                      // nn
    {"R", 9},   {"ER", 9},                                                     // RR
    {"AA", 10}, {"AE", 10}, {"AH", 10}, {"AY", 10}, {"AW", 10},                // aa
    {"EH", 11}, {"EY", 11},                                                    // E
    {"IH", 12}, {"IY", 12}, {"Y", 12},                                         // ih
    {"AO", 13}, {"OW", 13}, {"OY", 13},                                        // oh
    {"UW", 14}, {"UH", 14}, {"W", 14},                                         // ou
};
constexpr int kClasses = 15;

// Beams: the lattice keeps every phone within e^-46 of the best path (a few tens of thousands
// of links for 3 s); pocketsphinx's defaults (1e-48) keep five times as many for the same
// posteriors to two decimals, and twice the time.
constexpr const char* kBeam = "1e-20";
constexpr const char* kWordBeam = "1e-15";
// The lattice's acoustic scores are log-likelihoods of 10 ms frames that are far from
// independent: scaled by 1/10 before the forward-backward (the usual acoustic scale), the
// posteriors are spread over the competing phones instead of all on the best path.
constexpr double kAcousticScale = 0.1;
// 20 s: a few sentences, ~0.5 M lattice links at most; the cut is sought in the last 4 s.
constexpr Eigen::Index kMaxUtteranceFrames = 2000;
constexpr Eigen::Index kCutSearchFrames = 400;
// How much of a frame's posterior the transcript's alignment decides; the rest is the free
// phone loop's, which the models are trained on.
constexpr double kTranscriptWeight = 0.5;
// Decoders at once for a long input (one per core up to this): each holds its own copy of the
// acoustic model, ~20 MB.
constexpr std::size_t kMaxDecoders = 8;
constexpr std::size_t kShift = 160;  // pocketsphinx's 10 ms frame shift at 16 kHz

struct DecoderDeleter {
  void operator()(ps_decoder_t* d) const { ps_free(d); }
};

std::unique_ptr<ps_decoder_t, DecoderDeleter> MakeDecoder(const std::string& name) {
  // cmd_ln and pocketsphinx's log set process-wide state: one decoder is built at a time.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string root = ModelRoot();
  const std::string hmm = root + "/en-us/en-us", lm = root + "/en-us/en-us-phone.lm.bin";
  // The dictionary is the phones themselves (added below), so the phone LM's words decode.
  cmd_ln_t* config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-lm", lm.c_str(), "-dict",
                                 "/dev/null", "-logfn", "/dev/null", "-remove_silence", "no", "-fwdflat", "no",
                                 "-bestpath", "no", "-beam", kBeam, "-pbeam", kBeam, "-wbeam", kWordBeam, nullptr);
  if (config == nullptr) Fail("{}: pocketsphinx rejected its configuration", name);
  std::unique_ptr<ps_decoder_t, DecoderDeleter> ps(ps_init(config));
  cmd_ln_free_r(config);  // the decoder holds its own reference
  if (!ps)
    Fail("{}: pocketsphinx could not load its en-us acoustic model from {} (Debian package pocketsphinx-en-us, "
         "or set VOXFACE_POCKETSPHINX_MODELDIR; animate --no-phonetic leaves the phonetic stream out)",
         name, hmm);
  const std::size_t n = std::size(kPhones);
  for (std::size_t i = 0; i < n; ++i)
    if (ps_add_word(ps.get(), kPhones[i].phone, kPhones[i].phone, i + 1 == n) < 0)
      Fail("{}: pocketsphinx would not add the phone {}", name, kPhones[i].phone);
  return ps;
}

// The grammar as the decoder's "align" search, made current. Built here rather than by
// ps_set_jsgf_string, which leaks the parsed grammar in this pocketsphinx (LeakSanitizer).
void SetGrammar(ps_decoder_t* ps, const std::string& jsgf, const std::string& name) {
  jsgf_t* grammar = jsgf_parse_string(jsgf.c_str(), nullptr);
  if (grammar == nullptr) Fail("{}: pocketsphinx could not parse the transcript's alignment grammar", name);
  jsgf_rule_t* rule = jsgf_get_public_rule(grammar);
  // The decoder's language weight on the grammar's transitions, as ps_set_jsgf_string applies it.
  const auto lw = static_cast<float32>(cmd_ln_float_r(ps_get_config(ps), "-lw"));
  fsg_model_t* fsg = rule ? jsgf_build_fsg(grammar, rule, ps_get_logmath(ps), lw) : nullptr;
  const bool ok = fsg != nullptr && ps_set_fsg(ps, "align", fsg) >= 0 && ps_set_search(ps, "align") >= 0;
  if (fsg) fsg_model_free(fsg);  // the search holds its own reference
  jsgf_grammar_free(grammar);
  if (!ok) Fail("{}: pocketsphinx rejected the transcript's alignment grammar", name);
}

double LogSumExp(double a, double b) {
  if (a == -std::numeric_limits<double>::infinity()) return b;
  if (b == -std::numeric_limits<double>::infinity()) return a;
  const double m = std::max(a, b);
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

}  // namespace

const std::vector<std::string>& ColumnNames() {
  static const std::vector<std::string> names = {"ph_sil", "ph_PP", "ph_FF", "ph_TH", "ph_DD",
                                                 "ph_kk",  "ph_CH", "ph_SS", "ph_nn", "ph_RR",
                                                 "ph_aa",  "ph_E",  "ph_ih", "ph_oh", "ph_ou"};
  return names;
}

std::size_t AcousticColumns(const std::vector<std::string>& columns) {
  return static_cast<std::size_t>(
      std::count_if(columns.begin(), columns.end(), [](const std::string& c) { return c.rfind("ph_", 0) != 0; }));
}

// pocketsphinx's model folder: $VOXFACE_POCKETSPHINX_MODELDIR when set (a model installed
// elsewhere than Debian puts it), else the one pkg-config named at build time.
std::string ModelRoot() {
  const char* env = std::getenv("VOXFACE_POCKETSPHINX_MODELDIR");
  return env && *env ? std::string(env) : std::string(VOX_POCKETSPHINX_MODELDIR);
}

const std::vector<std::string>& Phones() {
  static const std::vector<std::string> phones = [] {
    std::vector<std::string> p;
    for (const PhoneClass& c : kPhones) p.push_back(c.phone);
    return p;
  }();
  return phones;
}

int ClassOf(const std::string& phone) {
  for (const PhoneClass& p : kPhones)
    if (phone == p.phone) return p.cls;
  // Fillers: SIL, <s>, </s>, <sil>, [NOISE], [SPEECH] (pocketsphinx's noise dictionary).
  if (phone == "SIL" || (!phone.empty() && (phone.front() == '<' || phone.front() == '['))) return 0;
  return -1;
}

namespace {

// One utterance's class posteriors per 10 ms frame into `post` (its rows), from the forward-
// backward over the lattice of the decoder's current search. False (and silence throughout) when
// the search found no path: a silent or too short input, or an alignment the audio cannot follow.
bool DecodeUtterance(ps_decoder_t* ps, const int16* pcm, std::size_t count, const std::string& name,
                     Eigen::Ref<Eigen::MatrixXd> post) {
  const Eigen::Index frames = post.rows();
  if (ps_start_utt(ps) < 0 || ps_process_raw(ps, pcm, count, FALSE, TRUE) < 0 || ps_end_utt(ps) < 0)
    Fail("{}: pocketsphinx failed to decode the audio", name);
  post.setZero();
  post.col(0).setOnes();
  int32 score = 0;
  if (ps_get_hyp(ps, &score) == nullptr) return false;  // no path reached the end
  ps_lattice_t* dag = ps_get_lattice(ps);  // owned by the decoder
  if (dag == nullptr) return false;
  const double log_base = std::log(logmath_get_base(ps_lattice_get_logmath(dag)));

  // The lattice's links, in order of their start frame: a topological order, since every link
  // starts after its source node's first frame.
  struct Link {
    int src, dst, start, end, cls;
    double score;
  };
  std::unordered_map<ps_latnode_t*, int> index;
  auto node = [&](ps_latnode_t* n) { return index.emplace(n, static_cast<int>(index.size())).first->second; };
  std::vector<Link> links;
  for (ps_latnode_iter_t* ni = ps_latnode_iter(dag); ni; ni = ps_latnode_iter_next(ni))
    for (ps_latlink_iter_t* li = ps_latnode_exits(ps_latnode_iter_node(ni)); li; li = ps_latlink_iter_next(li)) {
      ps_latlink_t* l = ps_latlink_iter_link(li);
      int16 start = 0;
      const int end = ps_latlink_times(l, &start);
      int32 ascr = 0;
      ps_latlink_prob(dag, l, &ascr);
      ps_latnode_t* src = nullptr;
      ps_latnode_t* dst = ps_latlink_nodes(l, &src);
      const int cls = ClassOf(ps_latlink_baseword(dag, l));
      links.push_back({node(src), node(dst), start, end, cls < 0 ? 0 : cls, kAcousticScale * ascr * log_base});
    }
  if (links.empty()) return false;
  std::stable_sort(links.begin(), links.end(), [](const Link& a, const Link& b) { return a.start < b.start; });
  const double kNone = -std::numeric_limits<double>::infinity();
  const std::size_t nodes = index.size();
  std::vector<char> has_in(nodes, 0), has_out(nodes, 0);
  for (const Link& l : links) has_out[l.src] = has_in[l.dst] = 1;
  std::vector<double> alpha(nodes, kNone), beta(nodes, kNone);
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!has_in[n]) alpha[n] = 0;  // the lattice's start
    if (!has_out[n]) beta[n] = 0;  // its end
  }
  for (const Link& l : links) alpha[l.dst] = LogSumExp(alpha[l.dst], alpha[l.src] + l.score);
  for (auto l = links.rbegin(); l != links.rend(); ++l) beta[l->src] = LogSumExp(beta[l->src], beta[l->dst] + l->score);
  double total = kNone;
  for (std::size_t n = 0; n < nodes; ++n)
    if (!has_out[n]) total = LogSumExp(total, alpha[n]);
  if (!std::isfinite(total)) return false;
  post.setZero();
  for (const Link& l : links) {
    const double p = std::exp(alpha[l.src] + l.score + beta[l.dst] - total);
    if (!(p > 0)) continue;
    for (int t = std::max(0, l.start); t <= l.end && t < frames; ++t) post(t, l.cls) += p;
  }
  // Frames no link covers (the end node's span, the last frames) are silence; every row is
  // renormalised against the pruning's rounding.
  for (Eigen::Index t = 0; t < frames; ++t) {
    const double sum = post.row(t).sum();
    if (sum > 1e-9) post.row(t) /= sum;
    else post.row(t).setZero(), post(t, 0) = 1;
  }
  return true;
}

// The free phone loop's posteriors of `pcm` into `post` (its 10 ms frames). Long inputs are
// decoded in utterances of at most kMaxUtteranceFrames, each cut at the quietest frame
// (`energy`, per 10 ms) of its last kCutSearchFrames (a pause, mostly): the lattice of an hour
// would not fit in memory, and pocketsphinx's batch CMN then follows a recording's changes. The
// cuts depend on the energy alone, so the utterances are known before any is decoded.
void LoopPosteriors(const std::vector<int16>& pcm, const std::vector<double>& energy, const std::string& name,
                    std::size_t decoders, const ProgressReporter& progress, Eigen::MatrixXd& post) {
  const Eigen::Index frames = post.rows();
  std::vector<std::pair<Eigen::Index, Eigen::Index>> spans;
  for (Eigen::Index start = 0; start < frames;) {
    Eigen::Index end = frames;
    if (frames - start > kMaxUtteranceFrames) {
      const Eigen::Index last = start + kMaxUtteranceFrames;
      end = last;
      for (Eigen::Index t = last - kCutSearchFrames; t < last; ++t)
        if (energy[static_cast<std::size_t>(t)] < energy[static_cast<std::size_t>(end - 1)]) end = t + 1;
    }
    spans.emplace_back(start, end);
    start = end;
  }
  // Each utterance by a decoder of its own: pocketsphinx carries state from one utterance to the
  // next (its noise estimate, its CMN's start), so the posteriors would depend on which utterance
  // came before on the same decoder. Fresh, every utterance is decoded as a training clip is.
  // Frames decoded so far, in whatever order the workers finish their utterances.
  std::atomic<int64_t> decoded{0};
  progress.Report(kPhoneStage, "frames", 0, frames);
  auto decode = [&](std::size_t k) {
    const auto [start, end] = spans[k];
    const std::size_t first = static_cast<std::size_t>(start) * kShift;
    const std::size_t count = end == frames ? pcm.size() - first : static_cast<std::size_t>(end - start) * kShift;
    DecodeUtterance(MakeDecoder(name).get(), pcm.data() + first, count, name, post.middleRows(start, end - start));
    progress.Report(kPhoneStage, "frames", decoded += end - start, frames);
  };
  // Independent utterances, so each core takes the next (each writes its own rows): the same
  // posteriors whatever the number of cores.
  const std::size_t cores = decoders > 0 ? decoders : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>({spans.size(), cores, kMaxDecoders});
  if (workers <= 1) {
    for (std::size_t k = 0; k < spans.size(); ++k) decode(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(workers);
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      try {
        for (std::size_t k; (k = next++) < spans.size();) decode(k);
      } catch (...) {
        errors[w] = std::current_exception();
        next = spans.size();  // the others stop after their current utterance
      }
    });
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

Eigen::MatrixXd FramePosteriors(const std::vector<float>& samples, const std::string& name,
                                const Transcript& transcript, std::size_t decoders,
                                const ProgressReporter& progress) {
  const auto frames = static_cast<Eigen::Index>(samples.size() / kShift);
  Eigen::MatrixXd post = Eigen::MatrixXd::Zero(frames, kClasses);
  if (frames == 0) return post;
  std::vector<int16> pcm(samples.size());
  std::vector<double> energy(static_cast<std::size_t>(frames), 0.0);  // per 10 ms frame
  // Triangular dither of one LSB, from a fixed seed (the same input gives the same posteriors):
  // digital silence has no spectrum for the cepstra to describe, and without it the decoder
  // hears phones in it.
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> half(-0.5, 0.5);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const float x = std::clamp(samples[i], -1.0f, 1.0f);
    const double dithered = static_cast<double>(x) * 32767.0 + half(rng) + half(rng);
    pcm[i] = static_cast<int16>(std::clamp<long>(std::lround(dithered), -32768, 32767));
    if (i / kShift < energy.size()) energy[i / kShift] += static_cast<double>(x) * x;
  }
  const std::vector<std::string> words = TranscriptWords(transcript.text);
  if (!words.empty()) {
    if (static_cast<double>(frames) * 0.01 > kMaxAlignedSeconds) {
      LogInfo("{}: {:.0f} s of audio is longer than the {:.0f} s a transcript is aligned to in one piece: "
              "the phonetic stream ignores the transcript", name, static_cast<double>(frames) * 0.01,
              kMaxAlignedSeconds);
    } else {
      std::vector<std::string> unknown;
      const std::string grammar = AlignmentGrammar(words, &unknown);
      if (!unknown.empty())
        LogInfo("{}: {} of the transcript's {} words are not in pocketsphinx's dictionary (\"{}\"...): "
                "aligned as free phones", name, unknown.size(), words.size(), unknown.front());
      const auto aligner = MakeDecoder(name);
      SetGrammar(aligner.get(), grammar, name);
      Eigen::MatrixXd aligned(frames, kClasses);
      // One utterance (kMaxAlignedSeconds at most): decoded in one call, which says nothing as it goes.
      progress.Report(kAlignStage, "frames", 0, frames);
      const bool found = DecodeUtterance(aligner.get(), pcm.data(), pcm.size(), name, aligned);
      progress.Report(kAlignStage, "frames", frames, frames);
      if (found) {
        LoopPosteriors(pcm, energy, name, decoders, progress, post);
        return kTranscriptWeight * aligned + (1.0 - kTranscriptWeight) * post;
      }
      LogInfo("{}: the transcript's words found no path through the audio: the phonetic stream uses the "
              "free phone loop", name);
    }
  }
  LoopPosteriors(pcm, energy, name, decoders, progress, post);
  return post;
}

Eigen::MatrixXd PhoneClassFeatures(const std::vector<float>& samples, Rational fps, Eigen::Index frames,
                                   const std::string& name, const Transcript& transcript,
                                   const ProgressReporter& progress) {
  if (frames < 0 || fps.value() <= 0) Fail("{}: phonetic features need a frame rate and count", name);
  // The decoder's 10 ms frames told as the caller's `frames`, the unit of the rest of its work.
  ProgressReporter in_frames;
  if (progress)
    in_frames = ProgressReporter([&](std::string_view stage, std::string_view unit, int64_t done, int64_t total) {
      progress.Report(stage, unit, total > 0 ? done * frames / total : 0, frames);
    });
  const Eigen::MatrixXd post = FramePosteriors(samples, name, transcript, 0, in_frames);
  Eigen::MatrixXd out(frames, kClasses);
  // pocketsphinx's frame i spans [i 10 ms, i 10 ms + 25.6 ms): centred 12.8 ms in.
  const double step = 0.010, centre = 0.0128, half = 0.5 / fps.value();
  for (Eigen::Index k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / fps.value();
    auto first = static_cast<Eigen::Index>(std::ceil((t - half - centre) / step));
    auto last = static_cast<Eigen::Index>(std::ceil((t + half - centre) / step)) - 1;
    first = std::clamp<Eigen::Index>(first, 0, std::max<Eigen::Index>(0, post.rows() - 1));
    last = std::clamp<Eigen::Index>(last, first, std::max<Eigen::Index>(0, post.rows() - 1));
    Eigen::RowVectorXd p = Eigen::RowVectorXd::Zero(kClasses);
    if (post.rows() == 0) p(0) = 1;
    else p = post.middleRows(first, last - first + 1).colwise().mean();
    out.row(k) = (p.array() + kPosteriorFloor).log().matrix();
  }
  return out;
}

}  // namespace vox::phonetic
