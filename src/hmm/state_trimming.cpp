#include "hmm/state_trimming.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "hmm/reestimation.h"

namespace vox::hmm {
namespace {

// Under MPI a rank holds only its own sequences' columns; the others are T_s x 0 and stay so.
std::vector<Eigen::MatrixXd> KeepAll(const std::vector<Eigen::MatrixXd>& log_b,
                                     const std::vector<bool>& keep) {
  std::vector<Eigen::MatrixXd> out;
  out.reserve(log_b.size());
  for (const auto& lb : log_b) out.push_back(lb.cols() == 0 ? lb : KeepColumns(lb, keep));
  return out;
}

double LogPosterior(const GaussianHmm& m, const std::vector<Eigen::MatrixXd>& log_b,
                    const StateTrimOptions& o, ForwardBackwardScratch& scratch, const Collective& ranks) {
  return TotalLogLikelihood(m, log_b, scratch, ranks) + LogPrior(m, o.z, o.covariance_prior);
}

}  // namespace

Eigen::MatrixXd KeepColumns(const Eigen::MatrixXd& log_b, const std::vector<bool>& keep) {
  VOX_ASSERT(static_cast<Eigen::Index>(keep.size()) == log_b.cols());
  const auto m = std::count(keep.begin(), keep.end(), true);
  Eigen::MatrixXd out(log_b.rows(), m);
  Eigen::Index c = 0;
  for (Eigen::Index i = 0; i < log_b.cols(); ++i)
    if (keep[static_cast<size_t>(i)]) out.col(c++) = log_b.col(i);
  return out;
}

StateTrimResult TrimStates(GaussianHmm& model, std::vector<Eigen::MatrixXd>& log_b,
                           const Eigen::VectorXd& occupancy, const StateTrimOptions& options,
                           ForwardBackwardScratch& scratch, const Collective& ranks) {
  VOX_ASSERT(occupancy.size() == model.States());
  StateTrimResult result;
  // Trivial case of §1.8: no occupancy -> remove outright (at most all but one state).
  std::vector<bool> keep(static_cast<size_t>(model.States()), true);
  std::vector<double> occ(occupancy.data(), occupancy.data() + occupancy.size());
  int alive = model.States();
  for (int i = 0; i < model.States() && alive > 1; ++i)
    if (occ[i] < options.unused_occupancy) {
      keep[i] = false;
      if (CanRemoveStates(model, keep)) {
        --alive;
        ++result.unused_removed;
      } else {
        keep[i] = true;
      }
    }
  if (result.unused_removed > 0) {
    model = RemoveStates(model, keep);
    log_b = KeepAll(log_b, keep);
    std::vector<double> kept;
    for (size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) kept.push_back(occ[i]);
    occ = kept;
  }
  double current = LogPosterior(model, log_b, options, scratch, ranks);
  result.log_posterior_before = current;
  // Candidates from the least occupied up (the likeliest to be redundant); `ids` tracks the
  // current index of each original candidate as earlier deletions renumber the survivors.
  std::vector<int> order(occ.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return occ[a] < occ[b]; });
  std::vector<int> ids(occ.size());
  std::iota(ids.begin(), ids.end(), 0);
  for (int original : order) {
    if (model.States() <= 1) break;
    const int j = ids[original];
    std::vector<bool> drop(static_cast<size_t>(model.States()), true);
    drop[j] = false;
    if (!CanRemoveStates(model, drop)) continue;
    GaussianHmm pruned = RemoveStates(model, drop);
    std::vector<Eigen::MatrixXd> pruned_b = KeepAll(log_b, drop);
    const double candidate = LogPosterior(pruned, pruned_b, options, scratch, ranks);
    if (std::isfinite(candidate) && candidate > current) {
      model = std::move(pruned);
      log_b = std::move(pruned_b);
      current = candidate;
      ++result.trimmed;
      for (int& id : ids)
        if (id > j) --id;
    }
  }
  result.log_posterior_after = current;
  return result;
}

}  // namespace vox::hmm
