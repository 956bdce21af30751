#include "features/feature_set.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace vox::features {

FeatureSetOptions::FeatureSetOptions() = default;
FeatureSetOptions::FeatureSetOptions(const FeatureSetOptions&) = default;
FeatureSetOptions::FeatureSetOptions(FeatureSetOptions&&) noexcept = default;
FeatureSetOptions& FeatureSetOptions::operator=(const FeatureSetOptions&) = default;
FeatureSetOptions& FeatureSetOptions::operator=(FeatureSetOptions&&) noexcept = default;
FeatureSetOptions::~FeatureSetOptions() = default;

namespace {

constexpr std::pair<FeatureGroup, const char*> kGroupNames[] = {
    {FeatureGroup::kRastaPlp, "rasta-plp"}, {FeatureGroup::kPlp, "plp"},
    {FeatureGroup::kLpc, "lpc"},            {FeatureGroup::kLpcc, "lpcc"},
    {FeatureGroup::kFormants, "formants"},  {FeatureGroup::kEnergy, "energy"},
    {FeatureGroup::kBands, "bands"},        {FeatureGroup::kPitch, "pitch"}};

bool Has(const std::vector<FeatureGroup>& groups, FeatureGroup g) {
  return std::find(groups.begin(), groups.end(), g) != groups.end();
}

}  // namespace

std::vector<FeatureGroup> ParseFeatureGroups(const std::string& list) {
  std::vector<FeatureGroup> groups;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    if (name.empty()) continue;
    const auto* it = std::find_if(std::begin(kGroupNames), std::end(kGroupNames),
                                  [&](const auto& p) { return name == p.second; });
    if (it == std::end(kGroupNames))
      FailOption("feature set: unknown feature group '{}' (known: rasta-plp, plp, lpc, lpcc, formants, "
           "energy, bands, pitch)", name);
    if (!Has(groups, it->first)) groups.push_back(it->first);
  }
  if (groups.empty()) FailOption("feature set: no feature group given");
  return groups;
}

std::string FeatureGroupName(FeatureGroup group) {
  for (const auto& [g, name] : kGroupNames)
    if (g == group) return name;
  return "?";
}

void FeatureSetOptions::Validate() const {
  if (groups.empty()) FailOption("feature options: no feature group selected");
  frame.Validate();
  plp.Validate();
  lpc.Validate();
  formants.Validate();
  bands.Validate();
  pitch.Validate();
  if (noise.enabled) noise.Validate();
}

FeatureSet::FeatureSet(const FeatureSetOptions& options, int sample_rate)
    : options_((options.Validate(), options)),
      layout_(FrameLayout::Make(options.frame, sample_rate)),
      spectrum_(layout_, options.spectrum) {
  const auto& g = options_.groups;
  const int nfft = spectrum_.nfft();
  for (FeatureGroup group : g) {
    switch (group) {
      case FeatureGroup::kRastaPlp:
      case FeatureGroup::kPlp: {
        PlpOptions o = options_.plp;
        o.rasta = group == FeatureGroup::kRastaPlp;
        auto& computer = o.rasta ? rasta_plp_ : plp_;
        computer = std::make_unique<PlpComputer>(o, spectrum_.num_bins(), sample_rate);
        if (options_.noise.enabled && !band_noise_)  // both PLP groups have the same bands
          band_noise_ = std::make_unique<NoiseSuppressor>(options_.noise, computer->num_bands(),
                                                          options_.frame.hop_s);
        for (int i = 0; i < computer->num_ceps(); ++i)
          columns_.push_back(fmt::format("{}_{}", o.rasta ? "rasta_plp" : "plp", i));
        break;
      }
      case FeatureGroup::kLpc:
      case FeatureGroup::kLpcc:
        if (!lpc_) lpc_ = std::make_unique<LpcComputer>(options_.lpc, layout_.window);
        for (int i = 1; i <= options_.lpc.order; ++i)
          columns_.push_back(fmt::format("{}_{}", group == FeatureGroup::kLpc ? "lpc" : "lpcc", i));
        break;
      case FeatureGroup::kFormants: {
        formants_ = std::make_unique<FormantComputer>(options_.formants, sample_rate);
        LpcOptions o = options_.lpc;
        o.order = formants_->lpc_order();
        formant_lpc_ = std::make_unique<LpcComputer>(o, layout_.window);
        for (int n = 1; n <= FormantComputer::kNumFormants; ++n) {
          columns_.push_back(fmt::format("f{}_hz", n));
          columns_.push_back(fmt::format("f{}_bw", n));
        }
        break;
      }
      case FeatureGroup::kEnergy:
        if (options_.noise.enabled)
          energy_noise_ = std::make_unique<NoiseSuppressor>(options_.noise, 1, options_.frame.hop_s);
        columns_.push_back("energy");
        break;
      case FeatureGroup::kBands:
        bands_ = std::make_unique<BandEnergyComputer>(options_.bands, nfft, spectrum_.num_bins(),
                                                      sample_rate);
        for (auto& name : bands_->ColumnNames()) columns_.push_back(name);
        break;
      case FeatureGroup::kPitch:
        pitch_ = std::make_unique<PitchComputer>(options_.pitch, sample_rate);
        f0_column_ = static_cast<int>(columns_.size());
        columns_.push_back("f0_hz");
        columns_.push_back("voicing");
        break;
    }
  }
}

FeatureSet::~FeatureSet() = default;

int FeatureSet::pitch_window() const { return pitch_ ? pitch_->window() : 0; }

std::unique_ptr<FeatureSet::Scratch> FeatureSet::MakeScratch() const {
  auto s = std::make_unique<Scratch>();
  s->spectrum = spectrum_.MakeScratch();
  if (rasta_plp_) s->rasta_plp = rasta_plp_->MakeScratch();
  if (plp_) s->plp = plp_->MakeScratch();
  if (lpc_) s->lpc = lpc_->MakeScratch();
  if (formant_lpc_) s->formant_lpc = formant_lpc_->MakeScratch();
  if (formants_) s->formants = formants_->MakeScratch();
  if (pitch_) s->pitch = pitch_->MakeScratch();
  s->power.assign(spectrum_.num_bins(), 0.0);
  s->a.assign(options_.lpc.order + 1, 0.0);
  s->cepstrum.assign(options_.lpc.order + 1, 0.0);
  s->formant_a.assign(formants_ ? formants_->lpc_order() + 1 : 0, 0.0);
  return s;
}

std::unique_ptr<FeatureSet::State> FeatureSet::MakeState() const {
  auto s = std::make_unique<State>();
  if (rasta_plp_) s->rasta = rasta_plp_->MakeRastaState();
  if (band_noise_) s->rasta_plp_noise = s->plp_noise = band_noise_->MakeState();
  if (energy_noise_) s->energy_noise = energy_noise_->MakeState();
  return s;
}

void FeatureSet::Compute(const float* frame, const float* pitch_frame, State* state,
                         double* row, Scratch* s) const {
  double total = spectrum_.Compute(frame, s->power.data(), &s->spectrum);
  if (energy_noise_) energy_noise_->Apply(&total, &state->energy_noise);
  const double log_energy = PowerSpectrumComputer::LogEnergy(total);
  if (lpc_) lpc_->Compute(frame, s->a.data(), &s->lpc);
  double* out = row;
  for (FeatureGroup group : options_.groups) {
    switch (group) {
      case FeatureGroup::kRastaPlp:
        rasta_plp_->Bands(s->power.data(), &s->rasta_plp);
        if (band_noise_) band_noise_->Apply(s->rasta_plp.bands.data(), &state->rasta_plp_noise);
        rasta_plp_->FromBands(&state->rasta, out, &s->rasta_plp);
        out += rasta_plp_->num_ceps();
        break;
      case FeatureGroup::kPlp:
        plp_->Bands(s->power.data(), &s->plp);
        if (band_noise_) band_noise_->Apply(s->plp.bands.data(), &state->plp_noise);
        plp_->FromBands(nullptr, out, &s->plp);
        out += plp_->num_ceps();
        break;
      case FeatureGroup::kLpc:
        for (int i = 1; i <= lpc_->order(); ++i) *out++ = s->a[i];
        break;
      case FeatureGroup::kLpcc: {
        // lpcc_1..p: c_n of 1/A(z); c_0 (log gain) is dropped, energy carries loudness.
        LpcToCepstrum(s->a.data(), lpc_->order(), lpc_->order() + 1, s->cepstrum.data());
        for (int i = 1; i <= lpc_->order(); ++i) *out++ = s->cepstrum[i];
        break;
      }
      case FeatureGroup::kFormants:
        formant_lpc_->Compute(frame, s->formant_a.data(), &s->formant_lpc);
        formants_->Compute(s->formant_a.data(), out, &s->formants);
        out += 2 * FormantComputer::kNumFormants;
        break;
      case FeatureGroup::kEnergy:
        *out++ = log_energy;
        break;
      case FeatureGroup::kBands:
        bands_->Compute(s->power.data(), out);
        out += bands_->num_bands();
        break;
      case FeatureGroup::kPitch:
        pitch_->Compute(pitch_frame, out, out + 1, &s->pitch);
        out += 2;
        break;
    }
  }
  VOX_ASSERT(out == row + dim());
}

}  // namespace vox::features
