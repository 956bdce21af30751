// The exchanges of a job's ranks (core/collective.h), on ranks that are threads
// (support/thread_ranks.h): shards cover every item once, and a gather gives every rank every
// item in order, or the lowest failing item's error.
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "core/collective.h"
#include "core/error.h"
#include "core/pack.h"
#include "support/thread_ranks.h"

namespace vox {
namespace {

TEST(Shard, ByCountCoversEveryItemOnceInRankOrder) {
  for (size_t count : {0u, 1u, 7u, 100u})
    for (int size = 1; size <= 9; ++size) {
      size_t next = 0;
      for (int r = 0; r < size; ++r) {
        const Shard s = ShardOf(count, r, size);
        EXPECT_EQ(s.begin, next);
        EXPECT_LE(s.end - s.begin, count / size + 1);
        next = s.end;
      }
      EXPECT_EQ(next, count) << count << " items on " << size << " ranks";
    }
}

TEST(Shard, ByWeightBalancesUnequalClipsAndCoversThemOnce) {
  // One long clip among short ones: weight, not count, decides the cut.
  const std::vector<double> w = {400, 50, 50, 50, 50, 50, 50, 50, 50};
  size_t next = 0;
  for (int r = 0; r < 2; ++r) {
    const Shard s = ShardByWeight(w, r, 2);
    EXPECT_EQ(s.begin, next);
    next = s.end;
  }
  EXPECT_EQ(next, w.size());
  EXPECT_EQ(ShardByWeight(w, 0, 2).end, 1u);  // the long clip alone is half the work
  // More ranks than items: some shards are empty, none overlaps.
  const std::vector<double> two = {1, 1};
  size_t covered = 0;
  for (int r = 0; r < 5; ++r) covered += ShardByWeight(two, r, 5).end - ShardByWeight(two, r, 5).begin;
  EXPECT_EQ(covered, 2u);
}

TEST(GatherItems, EveryRankGetsEveryItemInOrder) {
  for (int ranks : {1, 2, 3, 5}) {
    const std::vector<std::string> results = testing::RunOnThreadRanks(ranks, [](const Collective& c) {
      std::vector<size_t> computed;
      const std::vector<std::string> items = GatherItems(c, 11, [&](size_t i) {
        computed.push_back(i);
        return std::string(i, 'a' + static_cast<char>(i));
      });
      std::string joined;
      for (const std::string& s : items) joined += s + "|";
      // Each rank computed only its own shard.
      const Shard mine = ShardOf(11, c.rank(), c.size());
      EXPECT_EQ(computed.size(), mine.end - mine.begin);
      return joined;
    });
    for (const std::string& r : results) EXPECT_EQ(r, results.front()) << ranks << " ranks";
    EXPECT_EQ(results.front().substr(0, 8), "|b|cc|dd");
  }
}

TEST(GatherItems, TheLowestFailingItemsErrorReachesEveryRank) {
  const std::vector<std::string> seen = testing::RunOnThreadRanks(3, [](const Collective& c) {
    try {
      GatherItems(c, 9, [](size_t i) -> std::string {
        if (i == 4 || i == 8) Fail("clip {}: no face", i);
        return "ok";
      });
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  });
  for (const std::string& s : seen) EXPECT_EQ(s, "clip 4: no face");
}

TEST(GatherItems, AnOptionErrorStaysTheCallersMistake) {
  EXPECT_THROW(testing::RunOnThreadRanks(2, [](const Collective& c) {
                 GatherItems(c, 2, [](size_t) -> std::string { FailOption("--states: 1 is too few"); });
                 return std::string();
               }),
               OptionError);
}

TEST(Pack, EveryFieldRoundTripsBitForBit) {
  Packer p;
  Eigen::MatrixXd m(2, 3);
  m << 1.5, -0.0, 1e-310, std::numeric_limits<double>::infinity(), -7, 3;
  p.Int(-42);
  p.Double(-0.0);
  p.Text(std::string("clip \0 name", 11));
  p.Strings({"a", "", "ccc"});
  p.Doubles({0.1, 0.2});
  p.Ints({3, -4});
  p.Matrix(m);
  p.Vector(Eigen::VectorXd::LinSpaced(4, 0, 1));
  Unpacker u(p.bytes(), "test");
  EXPECT_EQ(u.Int(), -42);
  EXPECT_TRUE(std::signbit(u.Double()));
  EXPECT_EQ(u.Text(), std::string("clip \0 name", 11));
  EXPECT_EQ(u.Strings(), (std::vector<std::string>{"a", "", "ccc"}));
  EXPECT_EQ(u.Doubles(), (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(u.Ints(), (std::vector<int>{3, -4}));
  const Eigen::MatrixXd back = u.Matrix();
  EXPECT_EQ(std::memcmp(back.data(), m.data(), sizeof(double) * 6), 0);
  EXPECT_EQ(u.Vector(), Eigen::VectorXd::LinSpaced(4, 0, 1));
  EXPECT_NO_THROW(u.Finish());
}

TEST(Pack, ADamagedBufferIsAnErrorNamingIt) {
  Packer p;
  p.Matrix(Eigen::MatrixXd::Ones(10, 10));
  const std::string cut = p.bytes().substr(0, 100);
  Unpacker u(cut, "em.bin");
  try {
    u.Matrix();
    FAIL() << "a cut matrix was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("em.bin"), std::string::npos) << e.what();
  }
  Packer huge;
  huge.Int(1LL << 60);  // a length no buffer of this size holds
  Unpacker h(huge.bytes(), "clips.bin");
  EXPECT_THROW(h.Text(), Error);
}

}  // namespace
}  // namespace vox
