// The small parsers of user text (command-line values and option files): frame rates
// (Rational::Parse, --fps), feature groups (--set), Rhubarb's --exportFormat and
// --extendedShapes, the remap / estimator / initialisation / lip-channel names, and the track
// options table (`key=value` as the CLI's option flags set them, then Validate). The first byte
// picks the parser; the rest is the text, one `key=value` per line for the table.
#include <cstdint>
#include <sstream>
#include <string>

#include "features/feature_set.h"
#include "controls/mouth_cues.h"
#include "export/rhubarb_files.h"
#include "core/option_table.h"
#include "core/rational.h"
#include "fuzz_util.h"
#include "hmm/train_options.h"
#include "synth/vocal_hmm.h"
#include "track/mesh/lip_channel.h"
#include "track/track_option_fields.h"
#include "track/track_video.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(vox::fuzz::AsText(data + 1, size - 1));
  return vox::fuzz::Run([&] {
    switch (data[0] % 9) {
      case 0: vox::Rational::Parse(text); break;
      case 1: vox::features::ParseFeatureGroups(text); break;
      case 2: vox::exporting::ParseRhubarbFormat(text); break;
      case 3: vox::controls::TargetShapeSet(text); break;
      case 4: vox::synth::ParseRemapMode(text); break;
      case 5: vox::hmm::ParseEstimator(text); break;
      case 6: vox::hmm::ParseInitialisation(text); break;
      case 7: vox::track::ParseLipChannel(text); break;
      default: {
        vox::track::TrackVideoOptions options;
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) {
          const auto eq = line.find('=');
          if (eq == std::string::npos) continue;
          vox::SetOptionText(vox::track::TrackOptionFields(), line.substr(0, eq), line.substr(eq + 1), options);
        }
        options.Validate();
      }
    }
  });
}
