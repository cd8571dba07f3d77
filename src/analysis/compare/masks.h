// Pixel masks for `shadelab diff --mask`: which pixels the statistics include.
//
//  * From a file: an image of the same size whose FIRST channel > 0.5 marks an included pixel
//    (a PNG written white-on-black works; so does any single-channel EXR).
//  * From the AOV side files `<stem>.aov.exr` that `shadelab render --aov coverage,primid`
//    writes beside REF and TEST (image_io.h writeRenderOutput), channels "coverage" and
//    "primid" (image.h):
//      silhouette: coverage differs between REF and TEST, or is strictly between 0 and 1 in
//                  either: the pixels an object's outline passes through.
//      edges:      the primid of the pixel differs from one of its 4-neighbours (left, right,
//                  up, down) in REF or in TEST: triangle edges, both the mesh's internal
//                  edges (where interpolation seams show) and its outline.
//      interior:   coverage is exactly 1 in both, and no pixel of the 3x3 block around it is
//                  an edge pixel: surfaces well away from any triangle edge.
// What it does not do: it never guesses a missing AOV; a missing side file or channel is an
// InputError that says how to produce it.
#pragma once

#include <string>

#include "src/analysis/compare/idiff.h"
#include "src/core/image/image.h"

namespace shadelab::compare {

enum class MaskKind { Silhouette, Interior, Edges };

// The side file beside an image: "dir/stem.ext" -> "dir/stem.aov.exr".
std::string aovSidePath(const std::string& imagePath);

// First channel > 0.5. `file` names the mask in errors; a size different from width x height
// is an InputError.
PixelMask maskFromImage(const Image& image, int width, int height, const std::string& file);

// From the two AOV images (each with "coverage" and "primid"); the file names are for errors.
PixelMask maskFromAovs(MaskKind kind, const Image& refAov, const std::string& refAovFile,
                       const Image& testAov, const std::string& testAovFile);

// "silhouette" / "interior" / "edges" -> kind; nullopt for anything else (a file name).
std::optional<MaskKind> parseMaskKind(const std::string& text);

}  // namespace shadelab::compare
