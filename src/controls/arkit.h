// ARKit's 52 face blendshape coefficients (Apple's ARFaceAnchor.BlendShapeLocation names), in
// [0, 1], from the face measures: each driven one is defined geometrically on one measure
// (face_measures.h) and calibrated on the model's training data (calibration.h): 0 at the
// speaker's rest (the measure's median, or its 5th percentile for one-sided measures such as
// the jaw's opening), 1 at the training data's 99th percentile away from rest (1st for the
// measures that shrink). The order is Live Link Face's (its CSV columns), which every importer
// of those files expects. Shapes the 2D points cannot see (gaze, squint, cheek puff, tongue,
// dimples, shrugs, press, jaw forward) are written as 0 and listed by Undriven().
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controls/calibration.h"

namespace vox::controls {

// The 52 names, e.g. "eyeBlinkLeft", ..., "jawOpen", ..., "tongueOut".
const std::vector<std::string>& ArkitNames();
// The same in Live Link Face's CSV spelling ("EyeBlinkLeft").
std::string LiveLinkName(const std::string& arkit_name);
// Names written as 0 for want of a geometric definition on the tracked points.
std::vector<std::string> UndrivenArkit(const FaceMeasurer& measurer);

// T x kMeasureCount measures -> T x 52 coefficients, clamped to [0, 1].
Eigen::MatrixXd ArkitBlendshapes(const Eigen::MatrixXd& measures, const Calibration& calibration,
                                 const FaceMeasurer& measurer);

// One calibrated control: `measure` mapped so rest -> 0 and the far percentile -> 1 (values
// beyond either end clamped). `grows`: the control rises with the measure (else as it shrinks).
double Calibrated(double value, const Calibration& c, Measure m, bool grows, bool one_sided);

}  // namespace vox::controls
