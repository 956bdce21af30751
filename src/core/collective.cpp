#include "core/collective.h"

#include <algorithm>
#include <exception>

#include "core/error.h"
#include "core/pack.h"

namespace vox {

Collective::~Collective() = default;

namespace {

class Solo final : public Collective {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::string> AllGather(const std::string& bytes) const override { return {bytes}; }
  std::string Broadcast(const std::string& bytes, int) const override { return bytes; }
  void Tell(int) const override {}
  int Drain() const override { return 0; }
};

}  // namespace

const Collective& SingleProcess() {
  static const Solo solo;
  return solo;
}

Shard ShardOf(size_t count, int rank, int size) {
  VOX_ASSERT(size >= 1 && rank >= 0 && rank < size);
  const size_t n = static_cast<size_t>(size), r = static_cast<size_t>(rank);
  const size_t base = count / n, extra = count % n;
  const size_t begin = r * base + std::min(r, extra);
  return {begin, begin + base + (r < extra ? 1 : 0)};
}

Shard ShardByWeight(const std::vector<double>& weights, int rank, int size) {
  VOX_ASSERT(size >= 1 && rank >= 0 && rank < size);
  double total = 0;
  for (double w : weights) total += w;
  if (!(total > 0)) return ShardOf(weights.size(), rank, size);
  // Item i goes to the rank whose share holds the middle of its weight, so an item is never split
  // and the cut depends on the weights alone.
  auto owner = [&](size_t i, double before) {
    const double mid = (before + 0.5 * weights[i]) / total;
    return std::min(size - 1, static_cast<int>(mid * size));
  };
  Shard s{weights.size(), weights.size()};
  double before = 0;
  bool started = false;
  for (size_t i = 0; i < weights.size(); ++i) {
    const int o = owner(i, before);
    before += weights[i];
    if (o == rank && !started) {
      s.begin = i;
      started = true;
    }
    if (o > rank) {
      if (!started) s.begin = i;
      s.end = i;
      return s;
    }
  }
  if (!started) s.begin = weights.size();
  return s;
}

std::vector<std::string> GatherItems(const Collective& c, size_t count,
                                     const std::function<std::string(size_t)>& compute,
                                     const std::vector<double>& weights,
                                     const std::function<void(size_t)>& done) {
  VOX_ASSERT(weights.empty() || weights.size() == count);
  const Shard mine = weights.empty() ? ShardOf(count, c.rank(), c.size()) : ShardByWeight(weights, c.rank(), c.size());
  Packer out;
  out.Int(static_cast<std::int64_t>(mine.begin));
  out.Int(static_cast<std::int64_t>(mine.end - mine.begin));
  for (size_t i = mine.begin; i < mine.end; ++i) {
    // After a failure the rest of the shard is skipped: the job ends at the lowest failing item.
    try {
      std::string bytes = compute(i);
      out.Int(1);
      out.Text(bytes);
    } catch (const std::exception& e) {
      // An OptionError stays one (the caller's mistake, exit 2); anything else is the work's.
      out.Int(dynamic_cast<const OptionError*>(&e) ? 2 : 0);
      out.Text(DescribeException(e));
      break;
    }
    if (done) done(i);
  }
  const std::vector<std::string> all = c.AllGather(out.Take());
  std::vector<std::string> items(count);
  for (size_t r = 0; r < all.size(); ++r) {
    Unpacker in(all[r], "rank " + std::to_string(r) + "'s results");
    const auto begin = static_cast<size_t>(in.Int());
    const auto n = static_cast<size_t>(in.Int());
    for (size_t k = 0; k < n && !in.done(); ++k) {
      const std::int64_t status = in.Int();
      std::string bytes = in.Text();
      if (status == 2) throw OptionError(bytes);
      if (status == 0) throw Error(bytes);
      VOX_ASSERT(begin + k < count);
      items[begin + k] = std::move(bytes);
    }
  }
  return items;
}

}  // namespace vox
