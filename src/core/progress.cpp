#include "core/progress.h"

#include <algorithm>
#include <mutex>

namespace vox {

struct ProgressReporter::Shared {
  Callback callback;
  std::mutex mutex;
};

ProgressReporter::ProgressReporter() = default;
ProgressReporter::ProgressReporter(Callback callback) {
  if (!callback) return;
  shared_ = std::make_shared<Shared>();
  shared_->callback = std::move(callback);
}
ProgressReporter::ProgressReporter(const ProgressReporter& other) = default;
ProgressReporter::ProgressReporter(ProgressReporter&& other) noexcept = default;
ProgressReporter& ProgressReporter::operator=(const ProgressReporter& other) = default;
ProgressReporter& ProgressReporter::operator=(ProgressReporter&& other) noexcept = default;
ProgressReporter::~ProgressReporter() = default;

ProgressReporter::operator bool() const { return shared_ != nullptr; }

void ProgressReporter::Report(std::string_view stage, std::string_view unit, int64_t done, int64_t total) const {
  if (!shared_) return;
  total = std::max<int64_t>(total, 0);
  done = std::max<int64_t>(done, 0);
  if (total > 0) done = std::min(done, total);
  const std::lock_guard lock(shared_->mutex);
  shared_->callback(stage, unit, done, total);
}

}  // namespace vox
