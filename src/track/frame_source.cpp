// Frame sources for the tracker: a re-openable video file, or frames in memory.
#include "track/frame_source.h"

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::track {

VideoFileSource::VideoFileSource(std::string path) : path_(std::move(path)) { Rewind(); }

void VideoFileSource::Rewind() {
  reader_ = video::OpenVideo(path_);
  fps_ = reader_->info().fps.value();
  if (!(fps_ > 0)) Fail("{}: video stream has no frame rate", path_);
}

bool VideoFileSource::Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) {
  if (!reader_->Next(&frame_)) return false;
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
