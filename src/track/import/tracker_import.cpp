// The `import` backend: a tracks file made by another tool (or an earlier `voxface track`),
// read for the video it belongs to; the video gives the frame rate for files without times.
// Its one option (ImportBackendOptions::file) has no flag: training passes each clip's file.
#include "core/error.h"
#include "track/import/import_backend.h"
#include "track/import/tracks_import.h"
#include "track/tracker_registry.h"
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
  // A file to read, no frames to count.
  Tracks Track(const std::string& video, const ProgressReporter&) const override { return Track(video); }
  Tracks Track(FrameSource& frames) const override {
    Fail("{}: the import tracker reads a tracks file for a video, not frames", frames.name());
  }

 private:
  std::filesystem::path file_;
};

}  // namespace

void RegisterImportTracker(TrackerRegistry& registry) {
  TrackerBackend b;
  b.name = "import";
  b.options = ImportBackendOptions{};
  b.check_choice = [](const TrackVideoOptions& o) {
    if (o.tracker == "import" && o.Get<ImportBackendOptions>().file.empty())
      FailOption("the import tracker needs a tracks file");
  };
  b.make = [](const TrackVideoOptions& o) -> std::unique_ptr<Tracker> {
    const ImportBackendOptions& io = o.Get<ImportBackendOptions>();
    if (io.file.empty()) Fail("the import tracker needs a tracks file");
    return std::make_unique<ImportBackend>(io.file);
  };
  registry.Add(std::move(b));
}

}  // namespace vox::track
