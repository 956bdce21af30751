// The `import` backend: a tracks file made by another tool (or an earlier `voxface track`),
// read for the video it belongs to; the video gives the frame rate for files without times.
#include "core/error.h"
#include "track/tracker.h"
#include "track/import/tracks_import.h"
#include "video/video_reader.h"

namespace vox::track {

namespace {

class ImportBackend : public Tracker {
 public:
  explicit ImportBackend(std::filesystem::path file) : file_(std::move(file)) {}
  const char* name() const override { return "import"; }
  Tracks Track(const std::string& video) const override {
    const double fps = video::OpenVideo(video)->info().fps.value();
    return WithContext("tracks " + file_.string(), [&] { return ReadTracksFile(file_, fps); });
  }
  Tracks Track(FrameSource& frames) const override {
    Fail("{}: the import tracker reads a tracks file for a video, not frames", frames.name());
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

std::unique_ptr<Tracker> MakeImportTracker(const TrackVideoOptions& options) {
  if (options.import_file.empty()) Fail("the import tracker needs a tracks file");
  return std::make_unique<ImportBackend>(options.import_file);
}

}  // namespace vox::track
