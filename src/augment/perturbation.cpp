#include "augment/perturbation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "augment/codec.h"
#include "augment/fft_ops.h"
#include "augment/filter_graph.h"
#include "core/error.h"

namespace vox::augment {
namespace {

struct StepInfo {
  Step::Kind kind;
  const char* name;
  double lo, hi;  // the value's range (band: each edge)
};

// The ranges are what a recording plausibly spans: speed beyond +-25 % is a different voice
// class (a child, a cartoon) that time-stretching renders badly; an SNR below -10 dB buries the
// speech; codec rates are what LAME and libopus accept at 16 kHz.
constexpr StepInfo kSteps[] = {
    {Step::Kind::kSpeed, "speed", 0.8, 1.25},  {Step::Kind::kBand, "band", 20, 8000},
    {Step::Kind::kRate, "rate", 2000, 15999},  {Step::Kind::kNoise, "noise", -10, 60},
    {Step::Kind::kReverb, "reverb", 0.05, 3},  {Step::Kind::kMp3, "mp3", 8, 160},
    {Step::Kind::kOpus, "opus", 6, 256},
};

const StepInfo& Info(Step::Kind kind) {
  for (const StepInfo& s : kSteps)
    if (s.kind == kind) return s;
  Fail("augmentation: unknown step");
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, sep)) out.push_back(Trim(part));
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

double Number(const std::string& text, const std::string& step) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) Fail("augmentation step '{}': '{}' is not a number", step, text);
  return v;
}

void CheckRange(const StepInfo& info, double v, const std::string& step) {
  if (v < info.lo || v > info.hi)
    Fail("augmentation step '{}': {} must be in {}..{}", step, info.name, info.lo, info.hi);
}

Step ParseStep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) Fail("augmentation step '{}': expected name=value (speed, band, rate, noise, reverb, mp3, opus)", text);
  const std::string name = Trim(text.substr(0, eq)), value = Trim(text.substr(eq + 1));
  for (const StepInfo& info : kSteps) {
    if (name != info.name) continue;
    Step step{info.kind};
    if (info.kind == Step::Kind::kBand) {
      const auto dash = value.find('-');
      if (dash == std::string::npos) Fail("augmentation step '{}': expected band=LO-HI in Hz", text);
      step.a = Number(Trim(value.substr(0, dash)), text);
      step.b = Number(Trim(value.substr(dash + 1)), text);
      CheckRange(info, step.a, text);
      CheckRange(info, step.b, text);
      if (step.a >= step.b) Fail("augmentation step '{}': the low edge must be below the high one", text);
    } else {
      step.a = Number(value, text);
      CheckRange(info, step.a, text);
    }
    return step;
  }
  Fail("augmentation step '{}': unknown step '{}' (speed, band, rate, noise, reverb, mp3, opus)", text, name);
}

// splitmix64: independent streams from one seed for each copy and step.
std::uint64_t Mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double MeanPower(const std::vector<float>& x) {
  double s = 0;
  for (float v : x) s += static_cast<double>(v) * v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

void FitLength(std::size_t n, std::vector<float>* x) { x->resize(n, 0.0f); }

std::vector<float> Speed(const std::vector<float>& x, int rate, double factor) {
  // asetrate relabels the rate (everything x factor), aresample brings it back, atempo undoes
  // the duration change with WSOLA, leaving pitch and formants x factor at the clip's tempo.
  const long relabelled = std::lround(rate * factor);
  const double actual = static_cast<double>(relabelled) / rate;
  return FilterSamples(x, rate,
                       fmt::format("asetrate={},aresample={},atempo={:.9f}", relabelled, rate, 1.0 / actual));
}

std::vector<float> Noise(const std::vector<float>& x, int rate, double snr_db, std::uint64_t seed) {
  const double speech = MeanPower(x);
  if (speech <= 0) return x;  // digital silence has no level to be below
  std::vector<float> n = GenerateSamples(
      fmt::format("anoisesrc=color=pink:amplitude=1:sample_rate={}:seed={}", rate, seed % 2147483647u), rate, x.size());
  const double noise = MeanPower(n);
  if (noise <= 0) return x;
  const double gain = std::sqrt(speech / (noise * std::pow(10.0, snr_db / 10.0)));
  std::vector<float> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = x[i] + static_cast<float>(gain * n[i]);
  return out;
}

std::vector<float> Reverb(const std::vector<float>& x, int rate, double rt60, std::uint64_t seed) {
  // Direct sound, then a diffuse tail of Gaussian noise decaying 60 dB in rt60 seconds with as
  // much energy as the direct sound (0 dB direct-to-reverberant: a talker a few metres away).
  const std::size_t length = static_cast<std::size_t>(std::ceil(rt60 * rate)) + 1;
  std::mt19937_64 rng(seed);
  std::vector<float> h(length);
  double tail = 0;
  for (std::size_t k = 1; k < length; ++k) {
    // Box-Muller from the engine's raw output: the same numbers from every standard library.
    const double u1 = (static_cast<double>(rng() >> 11) + 1.0) / 9007199254740993.0;
    const double u2 = static_cast<double>(rng() >> 11) / 9007199254740992.0;
    const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
    const double v = g * std::exp(-6.907755 * static_cast<double>(k) / (rt60 * rate));  // ln(1000)
    h[k] = static_cast<float>(v);
    tail += v * v;
  }
  const float scale = tail > 0 ? static_cast<float>(1.0 / std::sqrt(tail)) : 0.0f;
  for (std::size_t k = 1; k < length; ++k) h[k] *= scale;
  h[0] = 1.0f;
  std::vector<float> y = Convolve(x, h);
  const double px = MeanPower(x), py = MeanPower(y);
  if (py > 0) {
    const float level = static_cast<float>(std::sqrt(px / py));
    for (float& v : y) v *= level;
  }
  return y;
}

}  // namespace

std::vector<Copy> ParseRecipe(const std::string& recipe) {
  const std::string text = Trim(recipe);
  std::vector<Copy> copies;
  if (text.empty() || text == "none") return copies;
  for (const std::string& copy_text : Split(text, ',')) {
    if (copy_text.empty()) Fail("augmentation '{}': an empty copy (two commas, or one at an end)", recipe);
    Copy copy;
    for (const std::string& step : Split(copy_text, '+')) {
      if (step.empty()) Fail("augmentation '{}': an empty step in '{}'", recipe, copy_text);
      copy.push_back(ParseStep(step));
    }
    copies.push_back(std::move(copy));
  }
  return copies;
}

std::string RecipeText(const std::vector<Copy>& copies) {
  if (copies.empty()) return "none";
  std::string out;
  for (const Copy& copy : copies) {
    if (!out.empty()) out += ",";
    for (std::size_t i = 0; i < copy.size(); ++i) {
      const Step& s = copy[i];
      if (i) out += "+";
      out += Info(s.kind).name;
      out += s.kind == Step::Kind::kBand ? fmt::format("={}-{}", s.a, s.b) : fmt::format("={}", s.a);
    }
  }
  return out;
}

std::vector<float> ApplyCopy(const Copy& copy, const std::vector<float>& samples, int rate, std::uint64_t seed) {
  std::vector<float> x = samples;
  for (std::size_t i = 0; i < copy.size(); ++i) {
    const Step& s = copy[i];
    const std::uint64_t step_seed = Mix(seed ^ Mix(i + 1));
    switch (s.kind) {
      case Step::Kind::kSpeed: x = Speed(x, rate, s.a); break;
      case Step::Kind::kBand:
        x = FilterSamples(x, rate, fmt::format("highpass=f={},lowpass=f={}", s.a, std::min(s.b, rate / 2.0 - 1)));
        break;
      case Step::Kind::kRate:
        if (s.a < rate) x = FilterSamples(x, rate, fmt::format("aresample={},aresample={}", std::lround(s.a), rate));
        break;
      case Step::Kind::kNoise: x = Noise(x, rate, s.a, step_seed); break;
      case Step::Kind::kReverb: x = Reverb(x, rate, s.a, step_seed); break;
      case Step::Kind::kMp3: x = CodecRoundTrip(x, rate, "libmp3lame", static_cast<int>(std::lround(s.a * 1000))); break;
      case Step::Kind::kOpus: x = CodecRoundTrip(x, rate, "libopus", static_cast<int>(std::lround(s.a * 1000))); break;
    }
    FitLength(samples.size(), &x);
    for (float& v : x) v = std::clamp(v, -1.0f, 1.0f);  // the features' input range
  }
  return x;
}

}  // namespace vox::augment
