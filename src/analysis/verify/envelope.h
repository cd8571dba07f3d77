// The conformance envelope: for every pixel, the colours a conforming OpenGL 2.1
// implementation may produce for this scene and method, built from the freedoms the
// specification grants and nothing more. `verify` judges an image against it (verdict.h).
//
// Two constructions, EnvelopeOptions::kind (`verify --envelope`):
//  * traversal (the default): one conservative traversal of the scene by the rasterizer, with
//    the envelope sink (raster/envelope.h has the argument): at each sample, every primitive
//    within the vertices' displacement radius of it, each with the range of values it can take
//    there (its attribute planes over the radius), the depth test's freedom between candidates
//    whose depths may tie, and the background only where no primitive, or pair of primitives
//    sharing an edge, surely covers the sample. A pixel admits a short list of colour ranges,
//    one per candidate; its colour must lie in one of them on all three channels at once.
//    The displacement radius of a vertex is the snapping radius of SUBPIXEL_BITS >= 4 plus the
//    float32 vertex pipeline's forward error bound for it (src/core/camera/float_pipeline.h),
//    which far from the origin can exceed the snapping radius many times: Envelope::maxRadiusPx
//    says how wide the envelope had to be.
//  * renders (the earlier construction, kept for comparison): four renders, the scene as drawn
//    and moved by 2 eps in three directions 120 degrees apart, each pixel admitting the range of
//    the four values, and every value of its 3 x 3 neighbourhood where the renders disagree on
//    the owner or a vertex is within eps. It knows no float32 error and no depth freedom.
//
// The freedoms (GL 2.1 sections), for both:
//  * Vertex snapping (§3.5.1 rasterizes window coordinates of finite precision; SUBPIXEL_BITS
//    >= 4, §6.2): a vertex may sit anywhere within 2^-(B+1) of its exact window position on each
//    axis, i.e. within eps = sqrt(2) 2^-5 pixel.
//  * Edge ownership (§3.5.1): a sample on a shared edge belongs to exactly one of the two
//    polygons, the implementation's choice; samples on edges are within eps of them.
//  * Interpolation (§3.5.1, eq. 3.8): colours and the fog coordinate are perspective-correct,
//    depth linear in window space (eq. 3.9). PERSPECTIVE_CORRECTION_HINT (§5.6) lets an
//    implementation trade eq. 3.8 for speed only when asked for GL_FASTEST:
//    EnvelopeOptions::allowAffine admits screen-space interpolation too.
//  * Polygons of more than three edges (§3.5.1): "a convex combination of the values of the
//    datum at the polygon's vertices" (traversal: the hull of the vertex values; renders: the
//    scanline polygon and its fan from the first vertex).
//  * Arithmetic (§2.1.1): float32 vertex transforms (traversal: bounded per vertex, above) and
//    float lighting and interpolation (below half a step of an 8-bit buffer where positions are
//    not extreme: the +-1 step below).
//  * Quantisation (§2.14.9): a colour is converted to the framebuffer's fixed point by rounding
//    to nearest; a value within float error of a half step may round either way. Each admitted
//    range [lo, hi] becomes the codes [round(255 lo) - 1, round(255 hi) + 1].
//
// What it does not allow: depth buffers of fewer than 24 bits, clipping against user planes,
// multisample resolve filters other than the box over `spp` samples, dithering (§4.1.9 allows
// it; disable it when capturing), and any per-fragment effect GL does not have.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "src/core/scene/float_precision.h"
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

enum class EnvelopeKind { Traversal, Renders };
const char* envelopeKindName(EnvelopeKind kind);  // "traversal", "renders"
// The inverse; throws InputError naming `option` for anything else.
EnvelopeKind parseEnvelopeKind(const std::string& name, const std::string& option = "--envelope");

struct EnvelopeOptions {
  render::Method method = render::Method::Gouraud;  // flat, gouraud or phong
  Viewport viewport;
  int spp = 1;
  int threads = 0;
  bool progress = false;
  bool allowAffine = false;  // also admit screen-space interpolation (GL_FASTEST)
  EnvelopeKind kind = EnvelopeKind::Traversal;
  bool floatPipeline = true;  // traversal: widen by the float32 vertex pipeline's error bound
  // The catalogue's renders (envelopeRequest): empty, or one entry per file row, 1 where the
  // diagnosis examines the image (render::Request::onlyRows).
  std::vector<char> onlyRows;
};

// Throws InputError for options buildEnvelope would refuse (method trace, sizes, samples).
void validateEnvelopeOptions(const EnvelopeOptions& options);

struct Envelope {
  int width = 0, height = 0;
  EnvelopeKind kind = EnvelopeKind::Traversal;
  // renders: the first render, the scene as drawn (no offset), the correct image verify's
  // catalogue varies. traversal: empty (renderAsDrawn makes it when a diagnosis needs it).
  Image asDrawn;
  int renders = 0;
  long ambiguousPixels = 0;  // pixels admitting more than one value (owner or depth undecided)
  double seconds = 0;        // rendering and combining
  // traversal: the largest vertex displacement radius (pixels) and the float32 pipeline's part
  // of it, the widening of colours for eye-position error, the candidates kept.
  double maxRadiusPx = 0, floatWindowPx = 0, colorSlack = 0;
  long candidates = 0;
  // Float32 arithmetic alone may move some vertex by more than GL's coarsest snapping step
  // (the lint's warning, src/core/scene/float_precision.h): the verdict says so.
  bool wide() const { return floatWindowPx > kFloatErrorWarningPx; }
  std::size_t index(int x, int y, int c) const {
    return (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(c);
  }
  // renders: per pixel and channel (R, G, B), file rows top first, the admitted 8-bit codes
  // [round(255 lo) - 1, round(255 hi) + 1] of the rendered range [lo, hi]. Empty for traversal.
  std::vector<std::int16_t> lowCodes, highCodes;
  int lowCode(int x, int y, int c) const { return lowCodes[index(x, y, c)]; }
  int highCode(int x, int y, int c) const { return highCodes[index(x, y, c)]; }
  // traversal: each pixel's admitted colour ranges (render::SampleEnvelope); a range [lo, hi]
  // admits the codes [round(255 lo) - 1, round(255 hi) + 1] (rangeCodes). Empty for renders,
  // whose pixels admit lowCodes..highCodes.
  render::SampleEnvelope ranges;
  bool hasRanges() const { return ranges.width > 0; }
};

// The admitted 8-bit codes of one traversal range, R, G, B.
inline void rangeCodes(const raster::ColorRange& r, int low[3], int high[3]) {
  // round(255 u / 65535) = round(u / 257), in integers.
  for (int c = 0; c < 3; ++c) {
    low[c] = (2 * int(r.lo[c]) + 257) / 514 - 1;
    high[c] = (2 * int(r.hi[c]) + 257) / 514 + 1;
  }
}

Envelope buildEnvelope(const Scene& scene, const EnvelopeOptions& options);

// The scene as drawn (envelopeRequest with no offset), the image the catalogue varies.
Image renderAsDrawn(const Scene& scene, const EnvelopeOptions& options);

// The request one envelope render makes (also the base the catalogue varies): the method,
// direct (double) evaluation, perspective-correct interpolation, and `offset`.
render::Request envelopeRequest(const EnvelopeOptions& options, glm::dvec2 offset);

}  // namespace shadelab::verify
