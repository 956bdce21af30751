// PNG files in memory, through libpng: the model's reference face, the previews' reference frame
// and the figure-eight plot. OpenCV's imgcodecs would do the same, but it loads GDAL and ~80
// other shared libraries into every `voxface` process at start-up (~0.1 s a command, most of
// which the dynamic loader spends looking up symbols), for these three calls.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

namespace vox::video {

// `image` (8-bit; 1 channel grey, 3 BGR or 4 BGRA, OpenCV's order) as PNG bytes. Byte for byte
// what cv::imencode(".png", image) writes (its defaults: the Sub filter, zlib level 1, the RLE
// strategy), so a model trained before this file keeps its bytes. Throws vox::Error otherwise.
std::vector<uint8_t> EncodePng(const cv::Mat& image);

// PNG bytes as an 8-bit BGR image (grey, palette and 16-bit files converted; alpha composited
// on black), as cv::imdecode(png, cv::IMREAD_COLOR) reads an 8-bit RGB file. Throws vox::Error
// with libpng's reason when the bytes are not a PNG it decodes.
cv::Mat DecodePng(std::span<const uint8_t> png);

}  // namespace vox::video
