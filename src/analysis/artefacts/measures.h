// The numbers behind the classic artefacts of interpolated shading (polygonal silhouettes,
// perspective distortion, orientation dependence, T-vertices, meaningless vertex normals,
// lost highlights, Mach bands), as image-space measures independent of how the images were
// made. `shadelab artefacts` renders the cases and calls these; tests call them on synthetic
// inputs with known answers.
//
// Each function documents its unit. Masks are read from a channel: a pixel is "in" when the
// value is > 0.5 (coverage AOV, or any 0/1 image).
#pragma once

#include <cstddef>
#include <vector>

#include "src/core/image/image.h"

namespace shadelab::artefacts {

// ---- analytic references ----

// Worst parameter error of screen-space (affine) against perspective-correct interpolation
// along a segment whose ends have clip w0 and w1, with r = w1 / w0 (>= 1 by symmetry):
// (sqrt(r) - 1) / (sqrt(r) + 1).
double perspectiveErrorBound(double depthRatio);

// Largest distance between a circle of radius R and the regular N-gon inscribed in it:
// R (1 - cos(pi / N)). For a UV sphere of N segments it is the silhouette's worst inset.
double polygonalSilhouetteBound(double radius, int segments);

// ---- masks and silhouettes ----

// Symmetric Hausdorff distance in pixels between the boundaries of two masks (channel c of
// each image): the largest distance from a boundary pixel of one mask to the nearest
// boundary pixel of the other. Both must have the same size. +inf when exactly one is empty,
// 0 when both are.
double hausdorffDistance(const Image& a, int channelA, const Image& b, int channelB);

// Crack and double-hit counts of a rasterization with additive counting: `count` holds the
// number of fragments each pixel received; `expected` is the mask of pixels the surface
// covers exactly (e.g. the tracer's coverage). A crack is a pixel inside the expected mask that
// received none; a double hit is one that received more than one.
struct CoverageDefects {
  std::size_t cracks = 0, doubleHits = 0, covered = 0;
};
CoverageDefects coverageDefects(const Image& count, int countChannel, const Image& expected,
                                int expectedChannel);

// ---- profiles ----

// A profile: values sampled at consecutive pixels along a row or column.
std::vector<double> rowProfile(const Image& image, int row, int channel, int x0, int x1);
std::vector<double> columnProfile(const Image& image, int column, int channel, int y0, int y1);

// Mach bands: the jump of the first derivative at sample i of a profile, the difference of
// the one-sided slopes (p[i+1] - p[i]) - (p[i] - p[i-1]). 0 on a linear ramp; a Gouraud edge
// between two triangles shows it where the ground truth is smooth.
double slopeJump(const std::vector<double>& profile, std::size_t i);

// Difference-of-Gaussians response (sigma and 1.6 sigma, the classic model of the lateral
// inhibition that makes Mach bands visible) of a 1-D profile, same length, edges clamped.
std::vector<double> differenceOfGaussians(const std::vector<double>& profile, double sigma);

// Spread (max - min) of each point's value across several renders: values[k][p] is point p in
// render k; returns one spread per point.
std::vector<double> spreadAcross(const std::vector<std::vector<double>>& values);

}  // namespace shadelab::artefacts
