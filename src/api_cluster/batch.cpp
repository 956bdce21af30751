// voxface::RunBatch and BatchInputs (include/voxface/cluster.hpp): many inputs, each rank's share
// on its own threads, failures recorded and the rest carried on.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "api/internal.h"
#include "api_cluster/cluster_impl.h"
#include "core/pack.h"

namespace voxface {

namespace {

namespace fs = std::filesystem;

int Threads(const BatchOptions& o, const Cluster& cluster) {
  if (o.threads > 0) return o.threads;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, cluster.impl().local_size));
}

// What one rank did: counts and failures (input index, message).
struct Part {
  int written = 0, skipped = 0;
  std::vector<std::pair<size_t, std::string>> failures;
};

std::string PackPart(const Part& p) {
  vox::Packer out;
  out.Int(p.written);
  out.Int(p.skipped);
  out.Int(static_cast<std::int64_t>(p.failures.size()));
  for (const auto& [i, message] : p.failures) {
    out.Int(static_cast<std::int64_t>(i));
    out.Text(message);
  }
  return out.Take();
}

void AddPart(const std::string& bytes, Part* into) {
  vox::Unpacker in(bytes, "a rank's batch report");
  into->written += static_cast<int>(in.Int());
  into->skipped += static_cast<int>(in.Int());
  const std::int64_t n = in.Int();
  for (std::int64_t k = 0; k < n; ++k) {
    const auto i = static_cast<size_t>(in.Int());
    into->failures.emplace_back(i, in.Text());
  }
}

}  // namespace

BatchReport RunBatch(const Cluster& cluster, const std::vector<BatchItem>& items,
                     const std::function<void(const BatchItem&)>& job, const BatchOptions& options,
                     const std::function<void(const BatchProgress&)>& progress) {
  const vox::Collective& ranks = *cluster.impl().ranks;
  // Round robin: neighbouring inputs (often of similar length) spread over the ranks.
  std::vector<size_t> mine;
  for (size_t i = static_cast<size_t>(ranks.rank()); i < items.size(); i += static_cast<size_t>(ranks.size()))
    mine.push_back(i);

  Part part;
  std::mutex lock;
  std::condition_variable changed;
  std::atomic<size_t> next{0};
  int finished = 0;  // under lock
  auto worker = [&] {
    for (size_t k; (k = next++) < mine.size();) {
      const BatchItem& item = items[mine[k]];
      bool skip = false, ok = true;
      std::string message;
      std::error_code ec;
      if (options.resume && fs::exists(item.output, ec)) {
        skip = true;
      } else {
        try {
          job(item);
        } catch (const std::exception& e) {
          ok = false;
          message = e.what();
        } catch (...) {
          ok = false;
          message = item.input + ": failed";
        }
      }
      std::lock_guard<std::mutex> g(lock);
      if (skip) ++part.skipped;
      else if (ok) ++part.written;
      else part.failures.emplace_back(mine[k], std::move(message));
      ++finished;
      changed.notify_one();
    }
  };
  const int threads = std::min<int>(Threads(options, cluster), static_cast<int>(std::max<size_t>(1, mine.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);

  // Only this thread talks to the other ranks (MPI_THREAD_FUNNELED): it reports progress while
  // the workers run.
  int reported = 0, others = 0;
  auto report = [&](int done_here) {
    if (!ranks.root()) {
      ranks.Tell(done_here - reported);
    } else {
      others += ranks.Drain();
      if (progress) progress({done_here + others, static_cast<int>(items.size())});
    }
    reported = done_here;
  };
  {
    std::unique_lock<std::mutex> g(lock);
    while (finished < static_cast<int>(mine.size())) {
      changed.wait_for(g, std::chrono::milliseconds(200));
      const int done_here = finished;
      g.unlock();
      if (done_here != reported || ranks.root()) report(done_here);
      g.lock();
    }
  }
  for (std::thread& t : pool) t.join();
  report(finished);

  // Every rank's part to every rank; rank 0's report is the job's.
  Part all;
  for (const std::string& bytes : ranks.AllGather(PackPart(part))) AddPart(bytes, &all);
  if (ranks.root() && progress) progress({static_cast<int>(items.size()), static_cast<int>(items.size())});
  std::sort(all.failures.begin(), all.failures.end());
  BatchReport out;
  out.total = static_cast<int>(items.size());
  out.written = all.written;
  out.skipped = all.skipped;
  for (auto& [i, message] : all.failures) out.failures.push_back({items[i].input, std::move(message)});
  return out;
}

std::vector<std::string> BatchInputs(const std::string& list) {
  return detail::Guard([&] {
    std::error_code ec;
    std::vector<std::string> out;
    if (fs::is_directory(list, ec)) {
      static const std::vector<std::string> kMedia = {".wav", ".flac", ".mp3", ".ogg", ".opus", ".m4a", ".aac",
                                                      ".aiff", ".aif", ".mp4", ".mov", ".mkv", ".webm", ".mpg",
                                                      ".avi", ".m4v", ".wma", ".caf"};
      for (const fs::directory_entry& e : fs::directory_iterator(list, ec)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (e.is_regular_file(ec) && std::find(kMedia.begin(), kMedia.end(), ext) != kMedia.end())
          out.push_back(e.path().string());
      }
      if (ec) vox::Fail("--batch {}: the folder cannot be read ({})", list, ec.message());
      std::sort(out.begin(), out.end());
      if (out.empty()) vox::Fail("--batch {}: the folder holds no audio or video files", list);
      return out;
    }
    std::ifstream in(list);
    if (!in) vox::Fail("--batch {}: cannot open the list", list);
    const fs::path base = fs::path(list).parent_path();
    for (std::string line; std::getline(in, line);) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
      const size_t start = line.find_first_not_of(" \t");
      if (start == std::string::npos || line[start] == '#') continue;
      const fs::path p = line.substr(start);
      out.push_back(p.is_absolute() || base.empty() ? p.string() : (base / p).string());
    }
    if (in.bad()) vox::Fail("--batch {}: reading the list failed", list);
    if (out.empty()) vox::Fail("--batch {}: the list names no inputs", list);
    return out;
  });
}

}  // namespace voxface
