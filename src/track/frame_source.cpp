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

bool VideoFileSource::Next(cv::Mat* gray, double* time_s) {
  if (!reader_->Next(&frame_)) return false;
  if (!frame_.gray.empty()) {
    frame_.gray.copyTo(*gray);
  } else {
    cv::cvtColor(frame_.bgr, *gray, cv::COLOR_BGR2GRAY);
  }
  *time_s = frame_.time_s;
  return true;
}

MemoryFrameSource::MemoryFrameSource(std::vector<cv::Mat> gray, double fps, std::string name)
    : frames_(std::move(gray)), fps_(fps), name_(std::move(name)) {
  for (const cv::Mat& m : frames_) VOX_ASSERT(m.type() == CV_8UC1);
}

bool MemoryFrameSource::Next(cv::Mat* gray, double* time_s) {
  if (next_ >= frames_.size()) return false;
  *gray = frames_[next_];
  *time_s = static_cast<double>(next_) / fps_;
  ++next_;
  return true;
}

}  // namespace vox::track
