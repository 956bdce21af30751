// voxface::TrackOptions and TrainOptions: the option tables of track/track_option_fields.h and
// pipeline/train_option_fields.h, set and read by key as text.
#include <memory>

#include "api/internal.h"
#include "api_train/train_impl.h"
#include "pipeline/train_option_fields.h"
#include "track/track_option_fields.h"

namespace voxface {

TrackOptions::TrackOptions() : impl_(std::make_unique<Impl>()) {}
TrackOptions::~TrackOptions() = default;
TrackOptions::TrackOptions(const TrackOptions& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
TrackOptions& TrackOptions::operator=(const TrackOptions& other) {
  *impl_ = *other.impl_;
  return *this;
}

const std::vector<OptionInfo>& TrackOptions::Describe() {
  static const std::vector<OptionInfo> info = detail::DescribeTable(vox::track::TrackOptionFields());
  return info;
}

void TrackOptions::Set(const std::string& key, const std::string& value) {
  detail::Guard([&] { vox::SetOptionText(vox::track::TrackOptionFields(), key, value, impl_->options); });
  impl_->given.push_back(key);
}

void TrackOptions::Validate() const {
  detail::Guard([&] { impl_->options.Validate(); });
}

std::vector<std::string> TrackOptions::IgnoredOptions() const {
  return detail::Guard([&] { return vox::track::IgnoredOptions(impl_->options, impl_->given); });
}

std::string TrackOptions::Get(const std::string& key) const {
  return detail::Guard([&] { return detail::GetOptionText(vox::track::TrackOptionFields(), key, impl_->options); });
}

TrainOptions::TrainOptions() : impl_(std::make_unique<Impl>()) {}
TrainOptions::~TrainOptions() = default;
TrainOptions::TrainOptions(const TrainOptions& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
TrainOptions& TrainOptions::operator=(const TrainOptions& other) {
  *impl_ = *other.impl_;
  return *this;
}

const std::vector<OptionInfo>& TrainOptions::Describe() {
  static const std::vector<OptionInfo> info = detail::DescribeTable(vox::pipeline::TrainOptionFields());
  return info;
}

void TrainOptions::Set(const std::string& key, const std::string& value) {
  detail::Guard([&] { vox::SetOptionText(vox::pipeline::TrainOptionFields(), key, value, impl_->options); });
  impl_->given.push_back(key);
}

std::string TrainOptions::Get(const std::string& key) const {
  return detail::Guard(
      [&] { return detail::GetOptionText(vox::pipeline::TrainOptionFields(), key, impl_->options); });
}

void TrainOptions::Validate() const {
  detail::Guard([&] { impl_->options.Validate(); });
}

std::vector<std::string> TrainOptions::IgnoredOptions() const {
  return detail::Guard([&] { return vox::track::IgnoredOptions(impl_->options.clips.track, impl_->given); });
}

}  // namespace voxface
