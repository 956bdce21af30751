// voxface::Tracks and voxface::Track: the tracker seam (track/track_video.h) behind the public
// API, as `voxface track` runs it.
#include <memory>

#include "api/internal.h"
#include "api_train/train_impl.h"
#include "core/file_format.h"
#include "preview/track_overlay.h"

namespace voxface {

Tracks::Tracks() : impl_(std::make_unique<Impl>()) {}
Tracks::Tracks(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Tracks::~Tracks() = default;
Tracks::Tracks(const Tracks& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Tracks::Tracks(Tracks&& other) noexcept : impl_(std::move(other.impl_)) {}
Tracks& Tracks::operator=(const Tracks& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Tracks& Tracks::operator=(Tracks&& other) noexcept {
  impl_ = std::move(other.impl_);
  return *this;
}

namespace {

void CheckIndex(const vox::track::Tracks& t, int frame, int point) {
  if (frame < 0 || frame >= t.frames() || point < 0 || point >= t.points())
    throw Error("Tracks: frame " + std::to_string(frame) + ", point " + std::to_string(point) +
                " is outside " + std::to_string(t.frames()) + " frames x " + std::to_string(t.points()) +
                " points");
}

}  // namespace

int Tracks::frames() const { return impl_->tracks.frames(); }
int Tracks::point_count() const { return impl_->tracks.points(); }
const std::vector<std::string>& Tracks::point_names() const { return impl_->tracks.names; }
double Tracks::fps() const { return impl_->tracks.fps; }
double Tracks::time(int frame) const {
  CheckIndex(impl_->tracks, frame, 0);
  return impl_->tracks.time_s[static_cast<std::size_t>(frame)];
}
double Tracks::x(int frame, int point) const {
  CheckIndex(impl_->tracks, frame, point);
  return impl_->tracks.x(frame, point);
}
double Tracks::y(int frame, int point) const {
  CheckIndex(impl_->tracks, frame, point);
  return impl_->tracks.y(frame, point);
}
double Tracks::confidence(int frame, int point) const {
  CheckIndex(impl_->tracks, frame, point);
  return impl_->tracks.conf(frame, point);
}
double Tracks::registered_x(int frame, int point) const {
  CheckIndex(impl_->tracks, frame, point);
  return impl_->tracks.rx(frame, point);
}
double Tracks::registered_y(int frame, int point) const {
  CheckIndex(impl_->tracks, frame, point);
  return impl_->tracks.ry(frame, point);
}
std::vector<std::pair<int, int>> Tracks::edges() const {
  std::vector<std::pair<int, int>> out;
  for (const vox::MeshEdge& e : impl_->tracks.edges) out.emplace_back(e.a, e.b);
  return out;
}

void Tracks::Save(const std::string& path) const {
  detail::Guard([&] { vox::track::WriteTracks(impl_->tracks, path); });
}

void Tracks::CheckOutputPath(const std::string& path) {
  detail::Guard([&] { vox::ChooseFormat(path, {".csv", ".json"}); });
}

void CheckOverlayPath(const std::string& path) {
  detail::Guard([&] { vox::ChooseFormat(path, {".mp4"}); });
}

Tracks Track(const std::string& video, const TrackOptions& options) { return Track(video, options, {}); }

Tracks Track(const std::string& video, const TrackOptions& options, const ProgressCallback& progress) {
  return detail::Guard([&] {
    options.Validate();
    const vox::track::TrackVideoOptions& o = options.impl().options;
    auto impl = std::make_unique<Tracks::Impl>();
    impl->tracks = vox::track::TrackVideo(video, o, detail::Reporter(progress));
    return Tracks(std::move(impl));
  });
}

void WriteTrackOverlay(const std::string& video, const Tracks& tracks, const std::string& path) {
  WriteTrackOverlay(video, tracks, path, {});
}

void WriteTrackOverlay(const std::string& video, const Tracks& tracks, const std::string& path,
                       const ProgressCallback& progress) {
  detail::Guard([&] { vox::preview::WriteTrackOverlay(video, tracks.impl().tracks, path, detail::Reporter(progress)); });
}

}  // namespace voxface
