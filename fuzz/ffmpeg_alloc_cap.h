// For the FFmpeg targets: FFmpeg's demuxers allocate what a chunk header claims before reading
// it (a 159-byte AVI asked av_malloc for 1.9 GB of extradata, then failed the read and freed
// it). On Linux that costs address space, not memory, and the open then fails with one line; it
// is FFmpeg's behaviour, not voxface's, and no wrapper can see the size first. The targets cap
// av_malloc at the fuzzer's own -malloc_limit_mb (512 MiB, fuzz/run.sh) with FFmpeg's knob, so
// such an open fails with ENOMEM and the fuzzer goes on looking for our bugs; an allocation of
// ours above the limit still stops it.
#pragma once

extern "C" {
#include <libavutil/mem.h>
}

namespace vox::fuzz {

inline void CapFfmpegAllocations() {
  static const bool capped = [] {
    av_max_alloc(512u << 20);
    return true;
  }();
  (void)capped;
}

}  // namespace vox::fuzz
