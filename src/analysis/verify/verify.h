// shadelab verify, as a library: is an image a legitimate rendering of the scene under GL
// 2.1's rules (envelope.h, verdict.h), and if not, what did the renderer do wrong
// (catalogue.h)? The CLI (src/cli/cmd_verify.cpp) reads the files and prints; this runs the
// job and builds its JSON record.
//
// JSON: scene, image, method, spp, width, height, pixels, violating, violating_percent,
// max_excess_steps, tolerate_percent, result ("conformant" | "within-tolerance" |
// "not-conformant"), exit_code, worst[{x, y, channel, value_code, admitted[lo, hi] (of the
// admitted range nearest the pixel's colour), excess_steps}], envelope{kind ("traversal" |
// "renders"), renders (0 for traversal), min_subpixel_bits, snapping_radius_px, max_radius_px
// (the largest vertex displacement radius used), float_pipeline (whether the float32 bound was
// added), float_window_px (its largest part of a radius), color_slack (colours widened for
// eye-position error), wide (float_window_px above 1/16 pixel), candidates (traversal: records
// kept), offsets_px[[x, y]] (renders only), allow_affine, ambiguous_pixels, seconds},
// diagnosis (absent when conformant or not asked){renders, seconds,
// status ("diagnosed" | "not-enough-evidence" | "unexplained", catalogue.h), diagnosed (the
// id of the diagnosis when the status is "diagnosed", else null), rule{min_support_pixels,
// min_consistency} (an entry is supported when explained_pixels >= min_support_pixels and
// consistency >= min_consistency; the diagnosis needs at least min_support_pixels violating
// pixels and one supported entry), examined_rows, rows, examined_violating (the rows the
// entries were drawn and scored on, catalogue.h Diagnosis, and the violating pixels there),
// entries[{id, description, status ("ranked" | "not-applicable" | "indistinguishable"),
// explained_pixels, explained_fraction (of examined_violating), differing_pixels (the pixels the
// entry changes), agreeing_pixels (of those, where the image agrees with the entry),
// consistency (agreeing_pixels / differing_pixels), supported, note}]}, ranked entries first
// (supported first, then by explained_fraction).
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "src/analysis/verify/catalogue.h"
#include "src/analysis/verify/envelope.h"
#include "src/analysis/verify/verdict.h"

namespace shadelab::verify {

struct VerifyOptions {
  EnvelopeOptions envelope;
  double tolerancePercent = 0.0;
  bool diagnose = true;     // run the catalogue when the image is not conformant
  DiagnosisRule diagnosis;  // when a catalogue match is a diagnosis (catalogue.h)
};

struct VerifyResult {
  Envelope envelope;
  Verdict verdict;
  std::optional<Diagnosis> diagnosis;
};

// `image`: RGB (at least three channels, R, G, B first) of the envelope's viewport.
VerifyResult verifyImage(const Scene& scene, const SceneReloader& reload, const VerifyOptions& options,
                         const Image& image);

nlohmann::json toJson(const VerifyResult& result, const VerifyOptions& options, const std::string& sceneFile,
                      const std::string& imageFile);

// The human summary: the verdict line, the worst pixels, the diagnosis' top entries.
std::string describe(const VerifyResult& result, const VerifyOptions& options);

}  // namespace shadelab::verify
