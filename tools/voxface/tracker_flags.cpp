// Tracker flags shared by the subcommands that track video.
#include "tracker_flags.h"

namespace vox::cli {

void AddTrackerFlags(CLI::App* app, track::TrackVideoOptions* o) {
  app->add_option("--tracker", o->tracker,
                  "Face tracker: dlib (68 landmarks, RTS-smoothed), mesh (TR-98-20's spring mesh of SSD "
                  "trackers, 26 points), hybrid (the mesh on the 68 points pulled toward dlib's fits)")
      ->check(CLI::IsMember({"dlib", "mesh", "hybrid"}))
      ->capture_default_str();
  app->add_option("--landmark-model", o->landmarks.model,
                  "dlib 68-point shape predictor (from Debian's libdlib-data)")
      ->capture_default_str();
  app->add_option("--threads", o->follow.threads, "dlib / hybrid: 2 or more decodes on its own thread")
      ->capture_default_str();
  app->add_flag("!--no-smooth", o->smooth, "dlib: keep the raw per-frame fits (no RTS smoothing)");
  app->add_option("--hybrid-prior-sd", o->hybrid.prior_sd_iod,
                  "hybrid: s.d. of a landmark fit's error, in inter-ocular distances (its pull on the mesh)")
      ->capture_default_str();
  app->add_option_function<std::string>(
         "--lip-channel", [o](const std::string& v) { o->track.lip_channel = track::ParseLipChannel(v); },
         "mesh / hybrid: the channel the lip points track in: lab-a (CIE a*), rg, r or gray")
      ->default_str(track::LipChannelName(o->track.lip_channel));
  app->add_option("--passes", o->track.passes, "mesh / hybrid: passes with spring re-estimation (TR-98-20 §2.1)")
      ->capture_default_str();
  app->add_option("--cascades", o->init.cascade_dir,
                  "mesh: folder of OpenCV cascade XML files (default: the opencv-data install)");
}

}  // namespace vox::cli
