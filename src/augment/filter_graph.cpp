#include "augment/filter_graph.h"

#include <algorithm>
#include <memory>

extern "C" {
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavutil/channel_layout.h>
#include <libavutil/frame.h>
#include <libavutil/opt.h>
}

#include "core/error.h"
#include "ffmpeg/handles.h"
#include "ffmpeg/log.h"

namespace vox::augment {
namespace {

struct GraphDeleter {
  void operator()(AVFilterGraph* g) const { avfilter_graph_free(&g); }
};
struct InOutDeleter {
  void operator()(AVFilterInOut* io) const { avfilter_inout_free(&io); }
};
using GraphPtr = std::unique_ptr<AVFilterGraph, GraphDeleter>;
using InOutPtr = std::unique_ptr<AVFilterInOut, InOutDeleter>;

// 1024 samples per pushed frame: FFmpeg's usual audio frame size; any size gives the same output.
constexpr int kChunk = 1024;

class Graph {
 public:
  // with_input: an abuffer source feeds the description's open input ("in").
  Graph(const std::string& description, int rate, bool with_input, int out_rate)
      : description_(description), rate_(rate) {
    ffmpeg::RouteFfmpegLog();
    ffmpeg::SetFfmpegLogLevel();
    graph_.reset(avfilter_graph_alloc());
    if (!graph_) Fail("audio filter '{}': out of memory", description_);
    // One thread: libavfilter's slice threading would not change the samples, but training runs
    // its own parallelism and a graph per clip is tiny.
    graph_->nb_threads = 1;
    int r = 0;
    if (with_input) {
      const std::string args =
          "time_base=1/" + std::to_string(rate) + ":sample_rate=" + std::to_string(rate) +
          ":sample_fmt=flt:channel_layout=mono";
      r = avfilter_graph_create_filter(&source_, avfilter_get_by_name("abuffer"), "in", args.c_str(), nullptr,
                                       graph_.get());
      Check(r, "creating its input");
    }
    r = avfilter_graph_create_filter(&sink_, avfilter_get_by_name("abuffersink"), "out", nullptr, nullptr,
                                     graph_.get());
    Check(r, "creating its output");
    // The description's end, brought to float mono at `out_rate` whatever its filters did.
    const std::string full = description_ + ",aformat=sample_fmts=flt:sample_rates=" + std::to_string(out_rate) +
                             ":channel_layouts=mono";
    InOutPtr inputs(avfilter_inout_alloc());
    InOutPtr outputs(with_input ? avfilter_inout_alloc() : nullptr);
    if (!inputs || (with_input && !outputs)) Fail("audio filter '{}': out of memory", description_);
    inputs->name = av_strdup("out");
    inputs->filter_ctx = sink_;
    inputs->pad_idx = 0;
    inputs->next = nullptr;
    if (outputs) {
      outputs->name = av_strdup("in");
      outputs->filter_ctx = source_;
      outputs->pad_idx = 0;
      outputs->next = nullptr;
    }
    AVFilterInOut* in_raw = inputs.release();
    AVFilterInOut* out_raw = outputs.release();
    r = avfilter_graph_parse_ptr(graph_.get(), full.c_str(), &in_raw, &out_raw, nullptr);
    avfilter_inout_free(&in_raw);
    avfilter_inout_free(&out_raw);
    Check(r, "parsing it");
    Check(avfilter_graph_config(graph_.get(), nullptr), "configuring it");
  }

  void Push(const float* samples, int count, std::int64_t pts) {
    ffmpeg::FramePtr frame(av_frame_alloc());
    if (!frame) Fail("audio filter '{}': out of memory", description_);
    frame->format = AV_SAMPLE_FMT_FLT;
    frame->sample_rate = rate_;
    av_channel_layout_default(&frame->ch_layout, 1);
    frame->nb_samples = count;
    frame->pts = pts;
    Check(av_frame_get_buffer(frame.get(), 0), "allocating a frame");
    std::copy(samples, samples + count, reinterpret_cast<float*>(frame->data[0]));
    Check(av_buffersrc_add_frame_flags(source_, frame.get(), 0), "taking samples");
  }

  void End() { Check(av_buffersrc_add_frame_flags(source_, nullptr, 0), "ending its input"); }

  // Appends what the graph has ready; false once it has ended. `limit`: stop after this many.
  bool Pull(std::vector<float>* out, std::size_t limit) {
    ffmpeg::FramePtr frame(av_frame_alloc());
    if (!frame) Fail("audio filter '{}': out of memory", description_);
    while (out->size() < limit) {
      const int r = av_buffersink_get_frame(sink_, frame.get());
      if (r == AVERROR(EAGAIN)) return true;
      if (r == AVERROR_EOF) return false;
      Check(r, "filtering");
      const float* p = reinterpret_cast<const float*>(frame->data[0]);
      out->insert(out->end(), p, p + frame->nb_samples);
      av_frame_unref(frame.get());
    }
    return true;
  }

 private:
  void Check(int r, const char* what) const {
    if (r < 0) Fail("audio filter '{}': FFmpeg failed {} ({})", description_, what, ffmpeg::AvErrorText(r));
  }

  std::string description_;
  int rate_;
  GraphPtr graph_;
  AVFilterContext* source_ = nullptr;  // owned by graph_
  AVFilterContext* sink_ = nullptr;
};

}  // namespace

std::vector<float> FilterSamples(const std::vector<float>& samples, int rate, const std::string& description,
                                 int out_rate) {
  Graph graph(description, rate, true, out_rate > 0 ? out_rate : rate);
  std::vector<float> out;
  out.reserve(samples.size() + samples.size() / 4);
  const std::size_t unlimited = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < samples.size(); i += kChunk) {
    const int n = static_cast<int>(std::min<std::size_t>(kChunk, samples.size() - i));
    graph.Push(samples.data() + i, n, static_cast<std::int64_t>(i));
    graph.Pull(&out, unlimited);
  }
  graph.End();
  while (graph.Pull(&out, unlimited)) {
  }
  return out;
}

std::vector<float> GenerateSamples(const std::string& description, int rate, std::size_t count) {
  Graph graph(description, rate, false, rate);
  std::vector<float> out;
  out.reserve(count);
  while (out.size() < count)
    if (!graph.Pull(&out, count)) break;
  if (out.size() < count) Fail("audio filter '{}': it ended after {} of {} samples", description, out.size(), count);
  out.resize(count);
  return out;
}

}  // namespace vox::augment
