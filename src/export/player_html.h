// The browser player: one self-contained HTML page (src/export/player_template.html, embedded in
// the library) that plays the input's audio in sync with the animated face — the model's
// reference photo warped by the motion, or the point mesh — over timelines of mouth opening,
// HMM state, confidence and Rhubarb mouth shapes (docs/player.md). Everything the page needs
// travels inside it: the data as one JSON block, the photo and the audio base64-encoded, so the
// page opens from disk with no network and a strict Content-Security-Policy.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "export/format.h"

namespace vox::exporting {

// A mouth cue: Rhubarb's letters A-H, X (controls/mouth_cues.h), seconds.
struct PlayerCue {
  double start = 0;
  double end = 0;
  char shape = 'X';
};

struct PlayerData {
  std::string title;                        // shown as the page title, e.g. the audio file name
  double fps = 25;                          // frame t is at t / fps seconds
  std::vector<std::string> point_names;     // P
  std::vector<std::pair<int, int>> edges;   // mesh edges (point indices)
  Eigen::MatrixXd points;                   // T x 2P: x0,y0,x1,y1,... per frame (registered face px)
  std::vector<int> states;                  // T, HMM state per frame (>= 0)
  Eigen::VectorXd confidence;               // T, in [0,1]
  Eigen::VectorXd mouth_opening;            // T, in [0,1] (calibrated opening)
  std::vector<PlayerCue> cues;              // contiguous mouth cues, in time order
  std::vector<std::uint8_t> reference_png;  // the model's reference frame; empty: mesh only
  Eigen::MatrixXd reference_points;         // P x 2, pixels in that PNG (may be empty with no PNG)
  std::string audio_mime;                   // "audio/wav", "audio/mpeg", ...
  std::vector<std::uint8_t> audio_bytes;    // the input's own audio; empty: the page runs a clock
};

// Writes the page. Throws vox::Error naming the field on inconsistent sizes (T across the
// per-frame arrays, P across names, points and reference points), NaN or Inf, an edge or cue out
// of range, a reference image that is not a PNG, or audio without a MIME type. Confidence and
// mouth opening outside [0,1] are clamped for display. Streams to `out`: an hour of motion is
// never held as text. Points are written as hundredths of a pixel, delta-coded along time.
void WritePlayerHtml(const PlayerData& data, std::ostream& out);

// The page as the registry's format "html" (.html, .htm): the model's reference face and mesh,
// the mouth controls, the input's own audio.
std::shared_ptr<const Format> MakePlayerFormat();

// The embedded page template; the data goes where kPlayerDataMarker stands.
std::string_view PlayerTemplate();
inline constexpr std::string_view kPlayerDataMarker = "@VOXFACE_DATA@";

}  // namespace vox::exporting
