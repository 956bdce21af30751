// The speaker's 3D head (TR-98-20 §2.4: "a textured low-poly 3D head"): MediaPipe's canonical
// face fitted to the model's reference frame and its points, textured from that frame, with a
// mouth cavity behind the lips, and the linear map that moves it with the points.
//
// Fit: (1) a scaled-orthographic pose (scale, rotation, 2D shift) of the canonical landmark
// vertices (landmark_vertices.h) onto the points, by least squares; (2) the pose's remaining
// 2D misfit at the landmarks spread over the mesh by the smooth deformation of deformer.h, so
// every landmark vertex lands on its point exactly; depth is the posed canonical depth.
// Texture: each vertex's place in the reference frame is its texture coordinate, so a frontal
// view of the unmoved head reproduces the frame — except where the mesh reaches past the
// tracked face outline (below the temples), which takes the colour just inside it instead of
// the background's. Motion: the same deformation of the points'
// displacements from the reference (Pose).
//
// Image frame (every position here): x right and y down in the reference's pixels, z away from
// the camera (px), so x, y are where a vertex is seen from the front; a right-handed frame.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace vox::head {

struct HeadFitOptions {
  // Depth of the mouth cavity behind the lips' rim, canonical units (~cm): deep enough that its
  // back reads as the dark inside of a mouth, shallower than the jaw so a turned head's cavity
  // stays inside the face.
  double cavity_depth = 1.2;
  // How far the cavity's back rim closes toward the mouth's centre (0: a straight tube, 1: a
  // cone): a taper shades the walls like the inside of cheeks.
  double cavity_taper = 0.35;
  void Validate() const;
};

struct Head {
  int width = 0, height = 0;    // the reference image, whose pixels the positions are in
  int face_vertices = 0;        // rows [0, face_vertices) are the face's, then the cavity's
  Eigen::MatrixX3d rest;        // V x 3 at the reference points (image frame)
  Eigen::MatrixX2d uv;          // V x 2 texture coordinates: u right, v down, in [0, 1] (glTF's)
  std::vector<std::array<int, 3>> face_triangles;    // ScreenArea > 0 where they face the camera
  std::vector<std::array<int, 3>> cavity_triangles;  // seen through the mouth (either side)
  Eigen::VectorXd cavity_shade;  // V - face_vertices: brightness of the interior colour, 0-1
  Eigen::MatrixXd weights;       // V x M: a vertex's (x, y) displacement per point displacement
  std::vector<int> points;       // M model point indices: the weights' columns
  Eigen::MatrixX2d reference;    // M x 2: those points in the reference frame
  double scale = 0;              // pixels per canonical unit
  double pose_rms = 0;           // RMS landmark misfit of the pose alone (px), before step (2)

  int vertices() const { return static_cast<int>(rest.rows()); }
  // The head for one frame: `frame` holds all the model's points as [x_0, y_0, x_1, y_1, ...]
  // (a row of runtime::Animation::points, strided as a column-major matrix's row is); `out`
  // (V x 3) is resized once and reused.
  using FrameRow = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;
  void Pose(const FrameRow& frame, Eigen::MatrixX3d& out) const;
};

// Half the cross product of triangle t's edges in x, y (image frame, y down): positive where the
// triangle faces the camera, with the windings of Head::face_triangles.
double ScreenArea(const Eigen::MatrixX3d& x, const std::array<int, 3>& t);

// `names` and `points` (P x 2, pixels) are the model's point names and reference points,
// `width` x `height` its reference image. Throws vox::Error when fewer than 8 points are ones the
// table knows, a point is not finite or far outside the image, or the points are degenerate
// (collinear, or coincident), so no pose can be fitted.
Head FitHead(const std::vector<std::string>& names, const Eigen::MatrixXd& points, int width, int height,
             const HeadFitOptions& options = {});

}  // namespace vox::head
