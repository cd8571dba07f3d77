// The conformance envelope: for every pixel, the range of colours a conforming OpenGL 2.1
// implementation may produce for this scene and method, built from the freedoms the
// specification grants and nothing more. `verify` judges an image against it (verdict.h).
//
// The freedoms, and how each widens the envelope:
//  * Vertex snapping (GL 2.1 §3.5.1 rasterizes window coordinates "of finite precision"; the
//    implementation-dependent SUBPIXEL_BITS of §6.2's tables is at least 4). A vertex may sit
//    anywhere within 2^-(B+1) of its exact window position on each axis, B >= kMinSubpixelBits,
//    i.e. within eps = sqrt(2) 2^-5 pixel. The envelope renders the scene as drawn (8 subpixel
//    bits, llvmpipe's rule) and three more times with the whole image moved by 2 eps in three
//    directions 120 degrees apart (render::RasterSettings windowOffset). For any edge within eps of a pixel
//    centre one of the three moves carries the edge across the centre each way, so both owners' values (or
//    the background) are in the envelope: edge ownership near edges. Inside a primitive, a linear datum f
//    moves by at most |grad f| eps under any snapping, and the three renders span at least f +- |grad f| eps.
//    (Perspective-correct values are ratios of linear functions, whose level sets are lines, so
//    their extremes over the triangle of the three moved centres, which holds the eps-disc, are
//    at its corners too.) Where the renders disagree on the owner (primitive id or coverage),
//    more than two primitives may own the centre (a vertex where several meet, primitives
//    smaller than eps near a horizon) and an owner's value varies over the part of the disc it
//    holds: there the envelope takes every value of the 3 x 3 neighbourhood in all four
//    renders, "either neighbour's value, or the background", a conservative superset. So it
//    does where a sample lies within eps of a projected vertex: the tip of a primitive narrower
//    than 120 degrees may reach it under some snapping though no moved render shows it. Where
//    all agree and no vertex is near, the centre lies inside that primitive for every snapping within eps
//    (the moved centres surround it and a primitive is convex).
//  * The interpolation rule (§3.5.1, eq. 3.8): colours and the fog coordinate are interpolated
//    perspective-correctly, depth linearly in window space (eq. 3.9). The specification requires
//    eq. 3.8; PERSPECTIVE_CORRECTION_HINT (§5.6) lets an implementation trade it for speed only
//    when asked for GL_FASTEST. So affine interpolation is outside the envelope unless
//    EnvelopeOptions::allowAffine, which adds the three moved renders with screen-space
//    interpolation. A polygon with more than three edges may use any convex combination of its
//    vertex values (§3.5.1): for scenes with polygons the envelope adds the three moved renders
//    of the fan from each polygon's first vertex (Mesa's) to those of the scanline-interpolated
//    polygon. (The fan from another vertex is conformant too, and in verify's catalogue.)
//  * Fill rule (§3.5.1): a sample exactly on a shared edge belongs to exactly one of the two
//    polygons; which one is the implementation's choice. Samples on edges are within eps of
//    them, so both owners are already admitted by the snapping freedom.
//  * Arithmetic (§2.1.1): per-vertex lighting in float rather than double, and float
//    interpolation, move a colour by far less than half a step of an 8-bit colour buffer; the
//    +-1 step below absorbs them.
//  * Quantisation (§2.14.9, final colour processing): a colour is converted to the
//    framebuffer's fixed point by rounding to nearest; a value within float error of a half
//    step may round either way. The
//    envelope is [round(lo) - 1, round(hi) + 1] in 8-bit steps of the rendered range [lo, hi].
//
// What it does not allow: depth-buffer precision ties between coincident surfaces (the
// scenes' business), clipping against user planes, multisample resolve filters other than
// the box over `spp` samples, dithering (§4.1.9 allows it; disable it when capturing), and any
// per-fragment effect GL does not have.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "src/core/scene/scene.h"
#include "src/render/render.h"

namespace shadelab::verify {

// The fewest subpixel bits GL 2.1 allows (SUBPIXEL_BITS >= 4).
inline constexpr int kMinSubpixelBits = 4;
// The largest displacement of a snapped vertex, in pixels: sqrt(2) 2^-(B+1).
double snappingRadius(int minSubpixelBits = kMinSubpixelBits);
// The window offsets the envelope renders: none, then three of length 2 snappingRadius, 120
// degrees apart.
std::vector<glm::dvec2> envelopeOffsets(int minSubpixelBits = kMinSubpixelBits);

// A value's 8-bit code: round(255 c) of c clamped to [0, 1] (NaN as 0), as GL stores it.
inline int eightBitCode(float v) {
  const double c = v >= 0.0f ? (v <= 1.0f ? double(v) : 1.0) : 0.0;
  return int(c * 255.0 + 0.5);
}

struct EnvelopeOptions {
  render::Method method = render::Method::Gouraud;  // flat, gouraud or phong
  Viewport viewport;
  int spp = 1;
  int threads = 0;
  bool progress = false;
  bool allowAffine = false;  // also admit screen-space interpolation (GL_FASTEST)
};

// Throws InputError for options buildEnvelope would refuse (method trace, sizes, samples).
void validateEnvelopeOptions(const EnvelopeOptions& options);

struct Envelope {
  int width = 0, height = 0;
  // The first render: the scene as drawn (no offset), the correct image verify's catalogue
  // varies.
  Image asDrawn;
  int renders = 0;
  long ambiguousPixels = 0;  // pixels whose owner differs between the moved renders
  double seconds = 0;        // rendering and combining
  std::size_t index(int x, int y, int c) const {
    return (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(c);
  }
  // Per pixel and channel (R, G, B), file rows top first: the admitted 8-bit codes
  // [round(255 lo) - 1, round(255 hi) + 1] of the rendered range [lo, hi].
  std::vector<std::int16_t> lowCodes, highCodes;
  int lowCode(int x, int y, int c) const { return lowCodes[index(x, y, c)]; }
  int highCode(int x, int y, int c) const { return highCodes[index(x, y, c)]; }
};

Envelope buildEnvelope(const Scene& scene, const EnvelopeOptions& options);

// The request one envelope render makes (also the base the catalogue varies): the method,
// direct (double) evaluation, perspective-correct interpolation, and `offset`.
render::Request envelopeRequest(const EnvelopeOptions& options, glm::dvec2 offset);

}  // namespace shadelab::verify
