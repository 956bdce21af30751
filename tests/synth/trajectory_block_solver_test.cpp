// The fixed-size kernel (D <= kMaxFixedBlockDim) against the dynamic-size one and a dense solve, on
// random SPD block-tridiagonal systems (algorithms.md §3.3).
#include "synth/trajectory_block_solver.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "core/error.h"
#include "synth/block_frame_kernels.h"
#include "synth/trajectory_test_util.h"

namespace vox::synth {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Stored blocks. Each A_tt = Q Qᵀ / D + (‖A_{t,t-1}‖ + ‖A_{t+1,t}‖ + 1) I, so A is SPD by block
// diagonal dominance whatever the random sub-diagonal blocks are.
class StoredSystem final : public BlockTridiagonalSystem {
 public:
  StoredSystem(Index frames, Index d, std::mt19937_64& rng) {
    for (Index t = 0; t < frames; ++t) sub_.push_back(testing::RandomNormal(d, d, rng));
    for (Index t = 0; t < frames; ++t) {
      const MatrixXd q = testing::RandomNormal(d, d, rng);
      double shift = 1.0 + (t > 0 ? sub_[t].norm() : 0.0);
      if (t + 1 < frames) shift += sub_[t + 1].norm();
      diag_.push_back(q * q.transpose() / static_cast<double>(d) +
                      shift * MatrixXd::Identity(d, d));
      rhs_.push_back(testing::RandomNormal(d, 1, rng));
    }
  }
  Index frames() const override { return static_cast<Index>(diag_.size()); }
  Index dim() const override { return diag_.front().rows(); }
  void Diagonal(Index t, MatrixXd& out) const override { out = diag_[t]; }
  // With split_ set, A_tt is also offered in place as diag_[t] − I plus I (even frames) or as
  // diag_[t] alone (odd frames), so both branches of the kernels' stored-diagonal path run.
  bool StoredDiagonal(Index t, const MatrixXd** first, const MatrixXd** second) const override {
    if (!split_) return false;
    if (t % 2 == 0) {
      *first = &minus_identity_[t];
      *second = &identity_;
    } else {
      *first = &diag_[t];
      *second = nullptr;
    }
    return true;
  }
  void Split() {
    split_ = true;
    identity_ = MatrixXd::Identity(dim(), dim());
    minus_identity_.clear();
    for (const MatrixXd& a : diag_) minus_identity_.push_back(a - identity_);
  }
  void SubDiagonal(Index t, MatrixXd& out) const override { out = sub_[t]; }
  void Rhs(Index t, VectorXd& out) const override { out = rhs_[t]; }

  MatrixXd DenseSolve() const {
    const Index d = dim(), n = frames() * d;
    MatrixXd a = MatrixXd::Zero(n, n);
    VectorXd b(n);
    for (Index t = 0; t < frames(); ++t) {
      a.block(t * d, t * d, d, d) = diag_[t];
      if (t > 0) {
        a.block(t * d, (t - 1) * d, d, d) = sub_[t];
        a.block((t - 1) * d, t * d, d, d) = sub_[t].transpose();
      }
      b.segment(t * d, d) = rhs_[t];
    }
    const VectorXd y = a.ldlt().solve(b);
    return Eigen::Map<const MatrixXd>(y.data(), d, frames()).transpose();
  }

  std::vector<MatrixXd> diag_, sub_;
  std::vector<VectorXd> rhs_;
  bool split_ = false;
  MatrixXd identity_;
  std::vector<MatrixXd> minus_identity_;
};

TEST(BlockTridiagonalSolver, FixedKernelMatchesDynamicAndDense) {
  for (Index d : {1, 2, 3, 7, 20, 32, 33}) {
    for (Index frames : {1, 2, 5, 60}) {
      std::mt19937_64 rng(static_cast<uint64_t>(d * 100 + frames));
      const StoredSystem system(frames, d, rng);
      BlockSolverScratch scratch;
      MatrixXd fixed, baseline, dynamic;
      SolveBlockTridiagonal(system, scratch, fixed);  // AVX2 + FMA where this CPU has them
      SolveBlockTridiagonal(system, scratch, baseline, BlockKernel::kFixedBaseline);
      SolveBlockTridiagonal(system, scratch, dynamic, BlockKernel::kDynamic);
      ASSERT_EQ(fixed.rows(), frames);
      ASSERT_EQ(fixed.cols(), d);
      EXPECT_LT(testing::RelativeError(fixed, dynamic), 1e-12) << "D " << d << " T " << frames;
      EXPECT_LT(testing::RelativeError(baseline, dynamic), 1e-12) << "D " << d << " T " << frames;
      if (frames * d <= 600) {
        EXPECT_LT(testing::RelativeError(fixed, system.DenseSolve()), 1e-10)
            << "D " << d << " T " << frames;
      }
    }
  }
}

TEST(BlockTridiagonalSolver, StoredDiagonalSumsGiveTheSameSolution) {
  for (Index d : {1, 3, 5, 20, 32}) {
    std::mt19937_64 rng(static_cast<uint64_t>(d + 7));
    StoredSystem system(9, d, rng);
    BlockSolverScratch scratch;
    MatrixXd plain, split_auto, split_baseline;
    SolveBlockTridiagonal(system, scratch, plain, BlockKernel::kDynamic);
    system.Split();
    SolveBlockTridiagonal(system, scratch, split_auto);
    SolveBlockTridiagonal(system, scratch, split_baseline, BlockKernel::kFixedBaseline);
    EXPECT_LT(testing::RelativeError(split_auto, plain), 1e-12) << "D " << d;
    EXPECT_LT(testing::RelativeError(split_baseline, plain), 1e-12) << "D " << d;
  }
}

TEST(BlockTridiagonalSolver, EveryKernelNamesTheFrameThatIsNotPositiveDefinite) {
  for (Index d : {3, 20, 40}) {
    std::mt19937_64 rng(static_cast<uint64_t>(d));
    StoredSystem system(6, d, rng);
    system.diag_[4] = -MatrixXd::Identity(d, d);
    for (BlockKernel kernel : {BlockKernel::kAuto, BlockKernel::kFixedBaseline, BlockKernel::kDynamic}) {
      BlockSolverScratch scratch;
      MatrixXd y;
      try {
        SolveBlockTridiagonal(system, scratch, y, kernel);
        ADD_FAILURE() << "D " << d << ": no error";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frame 4"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(BlockFrameKernels, BestIsTheAvx2BuildExactlyWhenTheCpuHasIt) {
  // The CPU probed here, independently of the dispatcher: on an x86-64 build with both AVX2 and
  // FMA the AVX2 kernels must be chosen, otherwise the baseline ones.
#if defined(__x86_64__) && defined(VOX_EXPECT_AVX2_BUILD)
  const bool cpu_has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  const bool cpu_has = false;
#endif
  for (int d : {1, 20, kernels::kMaxKernelDim}) {
    const kernels::FrameKernels* avx2 = kernels::Avx2Kernels(d);
    const kernels::FrameKernels& best = kernels::BestKernels(d);
    EXPECT_EQ(avx2 != nullptr, cpu_has) << d;
    EXPECT_EQ(&best, cpu_has ? avx2 : &kernels::BaselineKernels(d));
    EXPECT_STREQ(kernels::BaselineKernels(d).isa, "baseline");
    if (avx2) {
      EXPECT_STREQ(avx2->isa, "avx2+fma");
    }
  }
  std::printf("trajectory kernels on this CPU: %s\n", kernels::BestKernels(20).isa);
}

}  // namespace
}  // namespace vox::synth
