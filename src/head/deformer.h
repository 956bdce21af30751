// Smooth deformation of a triangle mesh from a few moved vertices ("handles"): the displacement
// field of least thin-plate (biharmonic) energy that takes every handle to its displacement and
// keeps the `still` vertices put. Linear in the handles' displacements, so it is computed once
// as a matrix and each frame costs one product (head_fit.h); the same matrix fits the canonical
// face to a speaker and moves it as the speaker talks.
//
// Energy: sum over vertices of |(L d)_i|^2 A_i with L the cotangent Laplacian (weights clamped
// at zero, so obtuse triangles cannot make it indefinite) and A_i the lumped (one-third) vertex
// area; i.e. d' L' M^-1 L d with M = diag(A). Minimising it over the free vertices gives
// Q_ff d_f = -Q_fh d_h with Q = L' M^-1 L, solved once by Cholesky for all handles.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace vox::head {

// V x H: row v is vertex v's displacement per unit displacement of each handle (handle rows are
// the identity's, still rows 0). Throws vox::Error when a handle repeats or is still, or when a
// part of the mesh has no handle and no still vertex (its displacement would be undetermined).
Eigen::MatrixXd BiharmonicWeights(const Eigen::MatrixX3d& vertices, const std::vector<std::array<int, 3>>& triangles,
                                  std::span<const int> handles, std::span<const int> still);

}  // namespace vox::head
