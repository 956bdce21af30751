#include "thread_ranks.h"

#include <barrier>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace vox::testing {
namespace {

struct Meeting {
  explicit Meeting(int n) : slots(static_cast<size_t>(n)), sync(n) {}
  std::vector<std::string> slots;
  std::barrier<> sync;
  std::mutex lock;
  int told = 0;
};

class ThreadRank final : public Collective {
 public:
  ThreadRank(int rank, Meeting* meeting) : rank_(rank), m_(meeting) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(m_->slots.size()); }
  std::vector<std::string> AllGather(const std::string& bytes) const override {
    m_->sync.arrive_and_wait();  // everyone has read the last exchange
    m_->slots[static_cast<size_t>(rank_)] = bytes;
    m_->sync.arrive_and_wait();
    return m_->slots;
  }
  std::string Broadcast(const std::string& bytes, int root) const override {
    return AllGather(rank_ == root ? bytes : std::string())[static_cast<size_t>(root)];
  }
  void Tell(int count) const override {
    const std::lock_guard<std::mutex> g(m_->lock);
    m_->told += count;
  }
  int Drain() const override {
    const std::lock_guard<std::mutex> g(m_->lock);
    const int n = m_->told;
    m_->told = 0;
    return n;
  }

 private:
  int rank_;
  Meeting* m_;
};

}  // namespace

std::vector<std::string> RunOnThreadRanks(int ranks, const std::function<std::string(const Collective&)>& body) {
  Meeting meeting(ranks);
  std::vector<std::string> out(static_cast<size_t>(ranks));
  std::vector<std::exception_ptr> errors(static_cast<size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r)
    threads.emplace_back([&, r] {
      const ThreadRank me(r, &meeting);
      try {
        out[static_cast<size_t>(r)] = body(me);
      } catch (...) {
        errors[static_cast<size_t>(r)] = std::current_exception();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace vox::testing
