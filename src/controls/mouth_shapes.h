// Rhubarb's mouth shapes (mouth_cues.h: A closed, B slightly open, C open, D wide, E slightly
// rounded, F puckered, G lower lip under the teeth, H tongue up, X rest) chosen per frame from
// the synthesised mouth (mouth_features.h), before Rhubarb's timing rules (MakeMouthCues) turn
// them into held cues. The thresholds are on the model's own calibrated scales (0 = the
// speaker's closed mouth or median width, 1 = the training data's 99th percentile), so the same
// numbers serve every speaker. H is never chosen: the tracked points do not see the tongue.
#pragma once

#include <vector>

#include "controls/mouth_cues.h"
#include "controls/mouth_features.h"

namespace vox::controls {

struct MouthShapeOptions {
  // Below this a speech frame is X (silence).
  double voiced = 0.5;
  // Opening bands: A below `closed` (lips in contact: the 5th-percentile mouth plus 12 % of the
  // range, a millimetre or so), B below `slightly_open`, C below `wide`, D above.
  double closed = 0.12;
  double slightly_open = 0.35;
  double wide = 0.70;
  // F: corners drawn in this far with the lips barely apart (below `pucker_open`); E: rounded
  // this far at any other opening.
  double puckered = 0.60;
  double pucker_open = 0.50;
  double rounded = 0.40;
  // G: lower lip rolled in this far while the mouth is no more than slightly open.
  double tucked = 0.60;
  void Validate() const;  // throws vox::Error
};

std::vector<MouthShape> ChooseMouthShapes(const MouthFeatures& mouth, const MouthShapeOptions& options = {});

}  // namespace vox::controls
