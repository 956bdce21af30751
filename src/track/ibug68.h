// The iBUG 300-W 68-point face markup (Sagonas et al. 2013), the point set of dlib's shape
// predictor and of OpenFace: the one table of its indices in voxface. Every tracker backend and
// importer that produces 68 points names them from here, and every stage that needs "the eye
// corners" or "the inner lips" of a 68-point set asks here.
//
// Index conventions (0-based, iBUG order): 0-16 face contour from the image-left ear round the
// chin (8) to the image-right ear; 17-21 image-left brow (outer to inner), 22-26 image-right brow
// (inner to outer); 27-30 nose bridge down to the tip; 31-35 nose base left to right; 36-41
// image-left eye, 42-47 image-right eye (clockwise from the outer / inner corner); 48-59 outer
// lip contour (48 and 54 the corners, 51 upper middle, 57 lower middle); 60-67 inner lip contour
// (60 and 64 the corners, 62 upper middle, 66 lower middle). "_l"/"_r" are the image's left and
// right, as in the 26-point template (track/face_template.h).
//
// Names: where a point is one of the 26-point template's (an eye corner, the nose tip, a mouth
// corner, the outer lip mid and quarter points, the chin, brows, jaw), it carries the template's
// name, so the metrics, action units and registration that look points up by name work on
// either set; the others have descriptive names. Names never change: models store them.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh_edge.h"
#include "track/face_template.h"

namespace vox::track::ibug68 {

inline constexpr int kPoints = 68;

// Named indices used by code (everything else goes through Names()).
inline constexpr int kEyeLeftOuter = 36, kEyeLeftInner = 39, kEyeRightInner = 42, kEyeRightOuter = 45;
inline constexpr int kNoseTip = 30;
inline constexpr int kMouthLeft = 48, kMouthRight = 54, kLipUpperMid = 51, kLipLowerMid = 57;
inline constexpr int kInnerLeft = 60, kInnerRight = 64, kInnerUpperMid = 62, kInnerLowerMid = 66;
inline constexpr int kChin = 8;

// The 68 point names in iBUG order.
const std::vector<std::string>& Names();
// The name of the inner-lip mid-points (62, 66): the mouth's real opening.
inline constexpr const char* kInnerUpperName = "lip_inner_upper_mid";
inline constexpr const char* kInnerLowerName = "lip_inner_lower_mid";

// Points rigid with the skull, for registering head motion: the four eye corners, the nose tip
// and the nostrils 32 / 34 — the 26-point template's stable set. Measured on 20 GRID clips
// (docs/tracking.md): adding the nose bridge (27-29, a ridge with no texture along it) or the
// whole nose base made the registered eye corners jitter 1.5-2x more and lowered the lip
// opening's correlation with speech.
const std::vector<int>& StableIndices();

// Mesh edges (first < second): the contour chains dlib and OpenFace draw (jaw, brows, nose
// bridge and base, both eyes and both lip contours closed), plus links that join them into one
// mesh (brows to eyes, eyes to the nose, nose to the upper lip, inner to outer lips, mouth
// corners to the jaw) for overlays and for springs.
const std::vector<MeshEdge>& Edges();

// Parts of the face, for per-part settings (the smoother's noise levels): contour, brows, the
// skull-fixed registration points (StableIndices), the rest of the nose, eyelids (blink),
// outer lips, inner lips.
enum Group { kContour = 0, kBrows, kSkull, kNose, kEyelids, kOuterLips, kInnerLips, kGroups };
Group GroupOf(int index);
std::vector<int> Groups();  // GroupOf for every index

// The 68 points as a mesh template (names, head-stable flags, Edges()) for the spring mesh of
// the hybrid backend. Its u, v box coordinates are unused (0): the hybrid mesh starts from the
// landmark fits, never from a face box.
FaceTemplate Template();

// True when `names` is the 68-point set, in this order.
bool IsIbug68(const std::vector<std::string>& names);

}  // namespace vox::track::ibug68
