#include "head/landmark_vertices.h"

#include <unordered_map>

#include "face/ibug68_names.h"

namespace vox::head {

std::span<const int> Ibug68Vertices() {
  static constexpr std::array<int, 68> kVertices = {
      // 0-16 face contour, image-left ear (the face's right) round the chin (152) to the
      // image-right ear: the mesh's outline from the temple down the cheek and jaw.
      162, 234, 93, 58, 172, 136, 149, 148, 152, 377, 378, 365, 397, 288, 323, 454, 389,
      // 17-21 image-left brow outer to inner, 22-26 image-right brow inner to outer: the brows'
      // lower arc.
      71, 63, 105, 66, 107, 336, 296, 334, 293, 301,
      // 27-30 nose bridge from between the eyes down to the tip; 31-35 nose base left to right
      // (alar base, nostril, subnasale).
      168, 197, 5, 4, 75, 97, 2, 326, 305,
      // 36-41 image-left eye: outer corner, upper lid (2), inner corner, lower lid (2);
      // 42-47 image-right eye: inner corner, upper lid (2), outer corner, lower lid (2).
      33, 160, 158, 133, 153, 144, 362, 385, 387, 263, 373, 380,
      // 48-59 outer lip contour clockwise on screen from the image-left corner: upper lip to 54,
      // lower lip back.
      61, 39, 37, 0, 267, 269, 291, 405, 314, 17, 84, 181,
      // 60-67 inner lip contour: left corner, upper (3), right corner, lower (3).
      78, 82, 13, 312, 308, 317, 14, 87};
  return kVertices;
}

std::span<const int> InnerLipRing() {
  static constexpr std::array<int, 20> kRing = {78,  191, 80,  81,  82, 13, 312, 311, 310, 415,
                                                308, 324, 318, 402, 317, 14, 87,  178, 88,  95};
  return kRing;
}

std::vector<MatchedLandmark> MatchLandmarks(const std::vector<std::string>& point_names) {
  const std::vector<std::string>& names = face::Ibug68Names();
  std::unordered_map<std::string, int> vertex_of;
  for (std::size_t i = 0; i < names.size(); ++i) vertex_of[names[i]] = Ibug68Vertices()[i];
  std::vector<MatchedLandmark> out;
  for (std::size_t p = 0; p < point_names.size(); ++p)
    if (const auto it = vertex_of.find(point_names[p]); it != vertex_of.end())
      out.push_back({static_cast<int>(p), it->second});
  return out;
}

}  // namespace vox::head
