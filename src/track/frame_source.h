// Where the tracker's frames come from. The spring re-estimation of TR-98-20 §2.1 runs "the
// video through the system" several times, so a source can be rewound; a file is re-decoded on
// each pass rather than held in memory (an hour of 360x288 video is 9 GB of gray frames).
// Every source yields 8-bit gray; the colour frame comes too when asked for and the source has
// one: the mesh's lip points track a colour channel (lip_channel.h), everything else is gray.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "video/video_reader.h"

namespace vox::track {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual double fps() const = 0;
  virtual const std::string& name() const = 0;
  // Starts again from frame 0.
  virtual void Rewind() = 0;
  // Next frame's 8-bit gray image and presentation time; false at the end. With `bgr` non-null
  // it also receives the 8-bit BGR frame, or is emptied when the source has no colour (gray-only
  // memory frames). Both Mats are refilled in place where the source allows (no per-frame
  // allocation once their size is set), or share the source's own frame (memory frames).
  virtual bool Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) = 0;
  bool Next(cv::Mat* gray, double* time_s) { return Next(gray, nullptr, time_s); }
};

// Frames of a video file through vox::video::OpenVideo (whose errors name the file).
class VideoFileSource : public FrameSource {
 public:
  explicit VideoFileSource(std::string path);
  double fps() const override { return fps_; }
  const std::string& name() const override { return path_; }
  const video::VideoInfo& info() const { return reader_->info(); }
  void Rewind() override;
  using FrameSource::Next;
  bool Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) override;

 private:
  std::string path_;
  void CheckDamage();  // at the end of a pass: fail on heavy damage, say truncation once

  std::unique_ptr<video::VideoReader> reader_;
  video::VideoFrame frame_;
  int64_t delivered_ = 0;  // frames of this pass
  bool warned_ = false;
  double fps_ = 0;
};

// Frames held in memory (synthetic tests, benchmarks): all 8-bit gray (CV_8UC1), or all 8-bit
// BGR (CV_8UC3), whose gray images are made once here. Gray-only frames have no colour to give:
// Next empties `bgr`, and the mesh's lip points then fall back to gray.
class MemoryFrameSource : public FrameSource {
 public:
  MemoryFrameSource(std::vector<cv::Mat> frames, double fps, std::string name = "<memory>");
  double fps() const override { return fps_; }
  const std::string& name() const override { return name_; }
  void Rewind() override { next_ = 0; }
  using FrameSource::Next;
  bool Next(cv::Mat* gray, cv::Mat* bgr, double* time_s) override;
  bool has_colour() const { return !bgr_.empty(); }

 private:
  std::vector<cv::Mat> gray_, bgr_;
  double fps_;
  std::string name_;
  size_t next_ = 0;
};

}  // namespace vox::track
