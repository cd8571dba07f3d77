#include "src/analysis/verify/verify.h"

#include <cstdio>

namespace shadelab::verify {

VerifyResult verifyImage(const Scene& scene, const SceneReloader& reload, const VerifyOptions& options,
                         const Image& image) {
  VerifyResult r;
  r.envelope = buildEnvelope(scene, options.envelope);
  r.verdict = judge(r.envelope, image, options.tolerancePercent);
  if (options.diagnose && r.verdict.violating > 0) {
    // The traversal envelope renders nothing; the catalogue needs the scene as drawn (and
    // renders nothing itself below the minimum support).
    if (r.envelope.asDrawn.empty() && r.verdict.violating >= options.diagnosis.minSupport)
      r.envelope.asDrawn = renderAsDrawn(scene, options.envelope);
    r.diagnosis =
        diagnose(scene, reload, options.envelope, image, r.verdict, r.envelope.asDrawn, options.diagnosis);
  }
  return r;
}

namespace {
const char* statusName(EntryStatus s) {
  switch (s) {
    case EntryStatus::Ranked: return "ranked";
    case EntryStatus::NotApplicable: return "not-applicable";
    case EntryStatus::Indistinguishable: return "indistinguishable";
  }
  return "?";
}
const char* channelName(int c) {
  return c == 0 ? "R" : c == 1 ? "G" : "B";
}
}  // namespace

nlohmann::json toJson(const VerifyResult& r, const VerifyOptions& o, const std::string& sceneFile,
                      const std::string& imageFile) {
  using nlohmann::json;
  const Verdict& v = r.verdict;
  json j;
  j["scene"] = sceneFile;
  j["image"] = imageFile;
  j["method"] = render::methodName(o.envelope.method);
  j["spp"] = o.envelope.spp;
  j["width"] = r.envelope.width;
  j["height"] = r.envelope.height;
  j["pixels"] = v.pixels;
  j["violating"] = v.violating;
  j["violating_percent"] = v.violatingPercent;
  j["max_excess_steps"] = v.maxExcess;
  j["tolerate_percent"] = v.tolerancePercent;
  j["result"] = outcomeName(v.outcome);
  j["exit_code"] = exitCode(v.outcome);
  json worst = json::array();
  for (const Violation& w : v.worst)
    worst.push_back({{"x", w.x},
                     {"y", w.y},
                     {"channel", channelName(w.channel)},
                     {"value_code", double(w.value) * 255.0},
                     {"admitted", {w.lowCode, w.highCode}},
                     {"excess_steps", w.excess}});
  j["worst"] = worst;
  json offsets = json::array();
  for (const glm::dvec2& off : envelopeOffsets()) offsets.push_back({off.x, off.y});
  j["envelope"] = {{"kind", envelopeKindName(r.envelope.kind)},
                   {"renders", r.envelope.renders},
                   {"ambiguous_pixels", r.envelope.ambiguousPixels},
                   {"min_subpixel_bits", kMinSubpixelBits},
                   {"snapping_radius_px", snappingRadius()},
                   {"max_radius_px", r.envelope.maxRadiusPx},
                   {"float_pipeline", o.envelope.floatPipeline && r.envelope.kind == EnvelopeKind::Traversal},
                   {"float_window_px", r.envelope.floatWindowPx},
                   {"color_slack", r.envelope.colorSlack},
                   {"wide", r.envelope.wide()},
                   {"candidates", r.envelope.candidates},
                   {"allow_affine", o.envelope.allowAffine},
                   {"seconds", r.envelope.seconds}};
  if (r.envelope.kind == EnvelopeKind::Renders) j["envelope"]["offsets_px"] = offsets;
  if (r.diagnosis) {
    const Diagnosis& d = *r.diagnosis;
    json entries = json::array();
    for (const Explanation& e : d.ranked)
      entries.push_back({{"id", e.entry.id},
                         {"description", e.entry.description},
                         {"status", statusName(e.status)},
                         {"explained_pixels", e.explained},
                         {"explained_fraction", e.fraction},
                         {"differing_pixels", e.differing},
                         {"agreeing_pixels", e.agreeing},
                         {"consistency", e.consistency},
                         {"supported", e.supported},
                         {"note", e.note}});
    const bool diagnosed = d.status == DiagnosisStatus::Diagnosed;
    j["diagnosis"] = {
        {"renders", d.renders},
        {"seconds", d.seconds},
        {"status", diagnosisStatusName(d.status)},
        {"diagnosed", diagnosed ? json(d.ranked.front().entry.id) : json(nullptr)},
        {"rule", {{"min_support_pixels", d.rule.minSupport}, {"min_consistency", d.rule.minConsistency}}},
        {"examined_rows", d.examinedRows},
        {"rows", d.rows},
        {"examined_violating", d.examinedViolating},
        {"entries", entries}};
  }
  return j;
}

std::string describe(const VerifyResult& r, const VerifyOptions& o) {
  const Verdict& v = r.verdict;
  std::string s;
  char line[512];
  std::snprintf(
      line, sizeof line, "verify (%s, spp %d): %ld of %ld pixels outside the GL 2.1 envelope (%.4f%%)\n",
      render::methodName(o.envelope.method), o.envelope.spp, v.violating, v.pixels, v.violatingPercent);
  s += line;
  for (std::size_t i = 0; i < v.worst.size() && i < 5; ++i) {
    const Violation& w = v.worst[i];
    std::snprintf(line, sizeof line, "  pixel %d,%d %s: %.1f, admitted %d..%d (%.1f steps outside)\n", w.x,
                  w.y, channelName(w.channel), double(w.value) * 255.0, w.lowCode, w.highCode, w.excess);
    s += line;
  }
  if (r.envelope.wide()) {
    std::snprintf(line, sizeof line,
                  "  the envelope is wide: float32 vertex arithmetic may move vertices by up to %.3g px here "
                  "(GL's snapping alone: %.3g px); the scene is far from the origin for its size on screen\n",
                  r.envelope.floatWindowPx, snappingRadius());
    s += line;
  }
  switch (v.outcome) {
    case Outcome::Conformant:
      s += "CONFORMANT: every pixel is a value a conforming GL implementation may produce\n";
      break;
    case Outcome::WithinTolerance:
      std::snprintf(line, sizeof line, "CONFORMANT WITHIN TOLERANCE: %.4f%% violating, --tolerate %.4g%%\n",
                    v.violatingPercent, v.tolerancePercent);
      s += line;
      break;
    case Outcome::NotConformant: s += "NOT CONFORMANT\n"; break;
  }
  if (r.diagnosis) {
    s += "diagnosis (" + std::to_string(r.diagnosis->renders) + " renders of the catalogue):\n";
    s += describe(*r.diagnosis);
  }
  return s;
}

}  // namespace shadelab::verify
