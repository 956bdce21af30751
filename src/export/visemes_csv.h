// The OVRLipSync visemes per frame as CSV (visemes_csv.cpp: the layout, and why).
#pragma once

#include <memory>
#include <ostream>

#include "controls/controls.h"
#include "export/format.h"
#include "runtime/animate.h"

namespace vox::exporting {

// Throws vox::Error when the weights are not frames x 15 or hold NaN or Inf.
void WriteVisemesCsv(const controls::Controls& controls, const runtime::Animation& animation, std::ostream& out);

std::shared_ptr<const Format> MakeVisemesCsvFormat();

}  // namespace vox::exporting
