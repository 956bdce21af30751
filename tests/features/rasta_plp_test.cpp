// rastamat known answers: PLP, RASTA-PLP, audspec and log energy of the four recordings in
// shared/fixtures/rastaplp (Octave rastamat output, README there), plus the algorithms.md §5.2
// numeric checks that need no fixture.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "features/feature_test_util.h"
#include "features/lpc.h"
#include "features/plp.h"
#include "features/power_spectrum.h"

namespace vox::features {
namespace {

using testing::ReadCsvMatrix;
using testing::ReadWav;
using testing::SharedPath;

struct Computed {
  Eigen::MatrixXd plp, rasta, audspec, logenergy;
};

Computed RunRastamatChain(const std::vector<float>& x, int rate,
                          SpectrumConvention convention = SpectrumConvention::kOctave) {
  const FrameLayout layout = FrameLayout::Make(FrameOptions{}, rate);
  PowerSpectrumOptions spectrum_options;
  spectrum_options.convention = convention;
  const PowerSpectrumComputer spectrum(layout, spectrum_options);
  PlpOptions plain_options;
  plain_options.rasta = false;
  const PlpComputer plain(plain_options, spectrum.num_bins(), rate);
  const PlpComputer rasta(PlpOptions{}, spectrum.num_bins(), rate);
  auto spectrum_scratch = spectrum.MakeScratch();
  auto plain_scratch = plain.MakeScratch();
  auto rasta_scratch = rasta.MakeScratch();
  auto state = rasta.MakeRastaState();
  const auto frames = layout.NumFrames(static_cast<std::int64_t>(x.size()));
  Computed out{Eigen::MatrixXd(frames, plain.num_ceps()), Eigen::MatrixXd(frames, rasta.num_ceps()),
               Eigen::MatrixXd(frames, plain.num_bands()), Eigen::MatrixXd(frames, 1)};
  std::vector<double> power(spectrum.num_bins()), ceps(plain.num_ceps()), bands(plain.num_bands());
  for (std::int64_t k = 0; k < frames; ++k) {
    out.logenergy(k, 0) =
        PowerSpectrumComputer::LogEnergy(spectrum.Compute(&x[k * layout.hop], power.data(), &spectrum_scratch));
    plain.filterbank().Apply(power.data(), bands.data());
    for (int b = 0; b < plain.num_bands(); ++b) out.audspec(k, b) = bands[b];
    plain.Compute(power.data(), nullptr, ceps.data(), &plain_scratch);
    for (int i = 0; i < plain.num_ceps(); ++i) out.plp(k, i) = ceps[i];
    rasta.Compute(power.data(), &state, ceps.data(), &rasta_scratch);
    for (int i = 0; i < rasta.num_ceps(); ++i) out.rasta(k, i) = ceps[i];
  }
  return out;
}

double MaxAbsError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

double MaxRelError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).cwiseAbs().array() / b.cwiseAbs().array().max(1e-12)).maxCoeff();
}

class RastaPlpShared : public ::testing::TestWithParam<std::string> {};

TEST_P(RastaPlpShared, MatchesRastamatFixtures) {
  const std::string base = SharedPath("fixtures/rastaplp/" + GetParam());
  if (base.empty() && SharedPath("fixtures/rastaplp").empty())
    GTEST_SKIP() << "../shared not present";
  const std::string stem = SharedPath("fixtures/rastaplp") + "/" + GetParam();
  int rate = 0;
  const std::vector<float> x = ReadWav(stem + ".wav", &rate);
  ASSERT_FALSE(x.empty()) << stem << ".wav";
  const Computed c = RunRastamatChain(x, rate);
  const Eigen::MatrixXd plp = ReadCsvMatrix(stem + ".plp8.csv");
  const Eigen::MatrixXd rasta = ReadCsvMatrix(stem + ".rastaplp8.csv");
  const Eigen::MatrixXd audspec = ReadCsvMatrix(stem + ".audspec.csv");
  const Eigen::MatrixXd logenergy = ReadCsvMatrix(stem + ".logenergy.csv");
  ASSERT_EQ(c.plp.rows(), plp.rows());
  ASSERT_EQ(c.plp.cols(), plp.cols());
  ASSERT_EQ(c.rasta.rows(), rasta.rows());
  ASSERT_EQ(c.audspec.cols(), audspec.cols());
  const double plp_err = MaxAbsError(c.plp, plp);
  const double rasta_err = MaxAbsError(c.rasta, rasta);
  const double audspec_rel = MaxRelError(c.audspec, audspec);
  const double energy_err = MaxAbsError(c.logenergy, logenergy);
  std::printf("%s: max |err| plp %.3g rasta-plp %.3g; audspec max rel %.3g; logenergy %.3g\n",
              GetParam().c_str(), plp_err, rasta_err, audspec_rel, energy_err);
  EXPECT_LT(plp_err, 1e-4);
  EXPECT_LT(rasta_err, 1e-4);
  EXPECT_LT(audspec_rel, 1e-6);
  EXPECT_LT(energy_err, 1e-6);
  // The RASTA start-up frames are identical (aspectrum == 1).
  EXPECT_LT((c.rasta.row(0) - c.rasta.row(3)).cwiseAbs().maxCoeff(), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Recordings, RastaPlpShared,
                         ::testing::Values("grid-bbaf2n-16k", "jfk-16k", "librivox-0870-16k",
                                           "librivox-0870-8k"));

TEST(RastaFilter, ImpulseResponseMatchesAlgorithmsMd) {
  // algorithms.md §5.2: impulse at frame 5 -> 0,0,0,0, 0.2, 0.288, 0.27072, 0.154477, -0.054792.
  const RastaFilter filter(1);
  auto state = filter.MakeState();
  const std::vector<double> expected = {0, 0, 0, 0, 0.2, 0.288, 0.27072, 0.154477, -0.054792};
  for (std::size_t n = 0; n < expected.size(); ++n) {
    double x = n == 4 ? 1.0 : 0.0;
    filter.Apply(&x, &state);
    EXPECT_NEAR(x, expected[n], 1e-6) << "frame " << n;
  }
}

TEST(BarkFilterbank, RowSumsMatchAlgorithmsMd) {
  // algorithms.md §5.2: fft2barkmx(256, 8000) is 17 x 129 with these row sums.
  const BarkFilterbank fb(129, 8000, 1.0);
  ASSERT_EQ(fb.num_bands(), 17);
  const std::vector<double> sums = {2.589483, 4.830879, 5.450955, 5.696330, 6.137929, 6.772100,
                                    7.616985, 8.640782, 9.894510, 11.433411, 13.252752, 15.386483,
                                    17.960615, 21.010475, 24.587257, 28.619459, 18.904264};
  for (int b = 0; b < 17; ++b) {
    std::vector<double> unit(129, 0.0), bands(17);
    double total = 0.0;
    for (int k = 0; k < 129; ++k) {
      unit.assign(129, 0.0);
      unit[k] = 1.0;
      fb.Apply(unit.data(), bands.data());
      total += bands[b];
    }
    EXPECT_NEAR(total, sums[b], 1e-5) << "band " << b;
  }
}

TEST(PlpComputer, MatlabConventionMatchesTransliteration) {
  // algorithms.md §5.2 (verify/rastaplp.py, MATLAB semantics): three sinusoids at 8 kHz, PLP
  // frame 0 and the RASTA-PLP start-up frame.
  std::vector<float> x(800);
  for (int n = 0; n < 800; ++n)
    x[n] = static_cast<float>(0.5 * std::sin(2 * M_PI * 440 * n / 8000.0) +
                              0.25 * std::sin(2 * M_PI * 1250 * n / 8000.0 + 0.3) +
                              0.1 * std::sin(2 * M_PI * 2600 * n / 8000.0));
  const Computed c = RunRastamatChain(x, 8000, SpectrumConvention::kMatlab);
  ASSERT_EQ(c.plp.rows(), 8);
  const std::vector<double> plp0 = {6.980820, -0.493408, -0.790595, -0.670572, -0.650836,
                                    -0.462547, -0.050287, 0.861189, -0.124451};
  const std::vector<double> rasta0 = {-0.809432, -0.409706, -0.260774, -0.253352, -0.181700,
                                      -0.137979, -0.086293, -0.047377, -0.000976};
  for (int i = 0; i < 9; ++i) {
    // float input rounding (the transliteration used doubles) stays far below 1e-5.
    EXPECT_NEAR(c.plp(0, i), plp0[i], 2e-5) << i;
    EXPECT_NEAR(c.rasta(0, i), rasta0[i], 2e-6) << i;
  }
}

}  // namespace
}  // namespace vox::features
