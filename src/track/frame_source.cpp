// Frame sources for the tracker: a re-openable video file, or frames in memory.
#include "track/frame_source.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/log.h"

namespace vox::track {

VideoFileSource::VideoFileSource(std::string path) : path_(std::move(path)) { Rewind(); }

void VideoFileSource::Rewind() {
  delivered_ = 0;
  reader_ = video::OpenVideo(path_);
  fps_ = reader_->info().fps.value();
  if (!(fps_ > 0)) Fail("{}: video stream has no frame rate", path_);
}

bool VideoFileSource::Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) {
  if (!reader_->Next(&frame_)) {
    CheckDamage();
    return false;
  }
  ++delivered_;
  if (!frame_.gray.empty()) {
    frame_.gray.copyTo(*gray);
  } else {
    cv::cvtColor(frame_.bgr, *gray, cv::COLOR_BGR2GRAY);
  }
  // Copied, not shared: a Mat the caller keeps would make the reader allocate a new frame.
  if (bgr) frame_.bgr.copyTo(*bgr);
  *time_s = frame_.time_s;
  return true;
}

// At the end of the stream: a video the decoder had to skip much of would be tracked as a
// different, shorter clip whose audio no longer matches. More than 1 % of the frames' worth of
// damaged packets, or fewer than 90 % of the frames the header's count (or duration x rate)
// states, fails; a smaller shortfall (a truncated tail) is said once and tracked as it is.
void VideoFileSource::CheckDamage() {
  const video::VideoInfo& info = reader_->info();
  const int64_t errors = reader_->errors();
  const int64_t stated = info.frame_count > 0 ? info.frame_count : std::llround(info.duration_s * fps_);
  if (errors > std::max<int64_t>(1, delivered_ / 100))
    Fail("{}: damaged: {} packets could not be decoded ({} frames read); re-encode or repair the video", path_,
         errors, delivered_);
  if (stated > 0 && static_cast<double>(delivered_) < 0.9 * static_cast<double>(stated) - 1)
    Fail("{}: damaged or truncated: {} of the {} frames its header states could be decoded; re-encode or repair "
         "the video",
         path_, delivered_, stated);
  if (warned_) return;
  if (errors > 0) LogInfo("track: {}: {} damaged packets skipped", path_, errors), warned_ = true;
  if (stated > 0 && delivered_ + 1 < stated)
    LogInfo("track: {}: the video ends after {} of the {} frames its header states (truncated?); tracking those",
            path_, delivered_, stated),
        warned_ = true;
}

MemoryFrameSource::MemoryFrameSource(std::vector<cv::Mat> frames, double fps, std::string name)
    : fps_(fps), name_(std::move(name)) {
  const bool colour = !frames.empty() && frames[0].type() == CV_8UC3;
  for (const cv::Mat& m : frames) VOX_ASSERT(m.type() == (colour ? CV_8UC3 : CV_8UC1));
  if (!colour) {
    gray_ = std::move(frames);
    return;
  }
  bgr_ = std::move(frames);
  gray_.resize(bgr_.size());
  for (size_t i = 0; i < bgr_.size(); ++i) cv::cvtColor(bgr_[i], gray_[i], cv::COLOR_BGR2GRAY);
}

bool MemoryFrameSource::Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) {
  if (next_ >= gray_.size()) return false;
  *gray = gray_[next_];
  if (bgr) {
    if (bgr_.empty()) {
      bgr->release();
    } else {
      *bgr = bgr_[next_];
    }
  }
  *time_s = static_cast<double>(next_) / fps_;
  ++next_;
  return true;
}

}  // namespace vox::track
