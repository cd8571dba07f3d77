// The diagnosis: when an image is not conformant, which known wrong or alternative behaviour
// explains it. Each catalogue entry is a real render of the scene with one behaviour changed
// (a scene-state toggle, a rasterizer variant switch, a transformed copy of the scene, or an
// operation on the correct image), never a guess from statistics. An entry explains a
// violating pixel when the image and the entry's render agree there within one 8-bit step on
// every channel.
//
// The entries (id: what the renderer did):
//   screen-space-interpolation  affine (window-space) instead of perspective-correct
//   other-triangulation         the other diagonal of each quad, the fan from vertex 1 of each polygon
//   flat-vs-smooth              flat instead of smooth shading, or smooth instead of flat
//   provoking-vertex            the first instead of the last provoking vertex (or the reverse)
//   normalize                   normals renormalised or not, against the scene's `normalize`
//   viewer                      an infinite viewer instead of a local one, or the reverse
//   two-sided                   two-sided lighting toggled
//   specular-model              Phong's reflection vector instead of Blinn's half vector (or the reverse)
//   per-fragment-lighting       per-fragment instead of per-vertex lighting (or the reverse)
//   fog-factor                  the fog factor interpolated instead of the fog coordinate
//   fog-distance                radial instead of eye-plane fog distance (or the reverse)
//   flipped-rows                the image upside down (glReadPixels' bottom-first rows)
//   srgb-encoded                the output sRGB-encoded
//   edge-ownership              the other fill rule on shared edges (conformant by §3.5.1)
//   light-world-space           light positions and spot directions given in world coordinates
//                               but taken as eye coordinates (glLightfv issued before the view
//                               transform was loaded: GL 2.1 §2.14.2 transforms a light's position
//                               by the modelview current when it is specified)
//   normals-inverted            every normal negated (vertex and facet normals)
//   normal-matrix-modelview     normals carried by the modelview's upper 3x3 itself instead of
//                               its inverse transpose (§2.11.3), renormalised as the scene says
//   dropped-term.global-ambient the light model's ambient (GL_LIGHT_MODEL_AMBIENT) left out
//   dropped-term.emission       the material's emission left out
//   dropped-term.attenuation    distance attenuation left out (k0 = 1, k1 = k2 = 0)
//   dropped-term.spot-exponent  the spot exponent left out (0: a hard-edged cone)
//   dropped-term.specular       the specular term left out
//   light-count.first-N         only the first N lights drawn, N = 1 .. 8 (GL's lights in
//                               order: the scene's punctual lights, then each area light's
//                               emulation); one entry per N below the scene's light count, and
//                               at most 8 (GL 2.1 guarantees 8 lights; a renderer that stops
//                               short of the count stops at a fixed limit)
//
// An entry that cannot differ on this scene (no fog, no specular term, one method, an identity
// camera for light-world-space, a rotation and uniform scale for normal-matrix-modelview) is
// not rendered, and its note says why; one whose render equals the correct image everywhere is
// reported as not distinguishable. Entries that need the scene file reloaded with its state
// changed (provoking-vertex, normalize) are skipped when no loader is given.
//
// Evidence. A match is a diagnosis only when it rests on enough pixels and is consistent
// (DiagnosisRule): the entry explains at least `minSupport` violating pixels, and among the
// pixels where the entry's render differs from the correct one by more than one step (it
// "changes" them), the image agrees with the entry (within one step) at a fraction of at
// least `minConsistency`. A renderer that really made mistake X agrees with X's render
// wherever X changes anything; a chance match (a stray pixel that happens to equal X's value
// at one sliver) agrees with X almost nowhere else. The same figure keeps an entry that only
// draws part of the image alike (another mistake overlapping the image's own) from being named
// when the image's mistake is not in the catalogue. Entries are ranked supported first, then by
// the fraction of violating pixels each explains.
//
// What this does not do: combinations of two mistakes, or behaviours outside this list.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "src/analysis/verify/envelope.h"
#include "src/analysis/verify/verdict.h"
#include "src/core/image/image.h"

namespace shadelab::verify {

// Loads the scene again with its state adjusted (gltf_loader.h LoadOptions::adjustState).
using SceneReloader = std::function<Scene(const std::function<void(SceneState&)>& adjust)>;

// The default evidence rule: a diagnosis rests on at least 10 violating pixels, and the image
// agrees with the entry at three quarters or more of the pixels the entry changes. The figures
// behind it (tests/verify/diagnosis_test.cpp at 128 x 128, tests/oracle/verify_mesa_test.cpp at
// 96 x 96): every real mistake of the catalogue explains 128 to 10,118 violating pixels, and
// its entry agrees at 0.997 or more when the rasterizer draws it, each mistake made without the
// catalogue's own switches (tests/verify/independent_mistakes.h; 0.88 or more with GL's coarsest
// 4 subpixel bits), and at 0.978 or more when Mesa does (llvmpipe, softpipe); a correct image with
// 1 to 10 pixels perturbed (at edges, inside, or set to a mistake's own value) gives its best
// match at most 10 pixels and an agreement of 0.004 at most; and on a real mistake every other
// entry (one that draws part of the image alike) agrees at 0.68 at most, so that without the
// mistake's own entry the diagnosis would be "unexplained" rather than a wrong name.
inline constexpr long kDefaultMinSupport = 10;
inline constexpr double kDefaultMinConsistency = 0.75;

struct DiagnosisRule {
  long minSupport = kDefaultMinSupport;            // >= 1
  double minConsistency = kDefaultMinConsistency;  // in [0, 1]
};

struct CatalogueEntry {
  std::string id;
  std::string description;  // what the renderer did, for this scene and method
};

enum class EntryStatus { Ranked, NotApplicable, Indistinguishable };

struct Explanation {
  CatalogueEntry entry;
  EntryStatus status = EntryStatus::Ranked;
  std::string note;        // why not applicable
  long explained = 0;      // violating pixels the entry's render matches (the support)
  double fraction = 0;     // explained / violating
  long differing = 0;      // pixels the entry changes: its render differs from the correct one
  long agreeing = 0;       // of those, pixels where the image agrees with the entry
  double consistency = 0;  // agreeing / differing
  bool supported = false;  // explained >= minSupport and consistency >= minConsistency
};

enum class DiagnosisStatus {
  Diagnosed,          // at least one entry is supported; the first ranked entry is the diagnosis
  NotEnoughEvidence,  // fewer violating pixels than minSupport, or no entry explains that many
  Unexplained,        // entries explain enough pixels, but none consistently (or none explains any)
};
const char* diagnosisStatusName(DiagnosisStatus status);  // "diagnosed", "not-enough-evidence", "unexplained"

struct Diagnosis {
  std::vector<Explanation> ranked;  // Ranked entries (supported first, best first), then the others
  long violating = 0;
  // The rows the entries were drawn and scored on: every band of 8 rows holding a violating
  // pixel, or an evenly spaced choice of at most a quarter of the image's bands (at least 8)
  // among them, and an evenly spaced choice of half as many of the other bands (at least 2);
  // the violating pixels there. Every count of an Explanation is over these rows.
  int examinedRows = 0, rows = 0;
  long examinedViolating = 0;
  DiagnosisRule rule;
  DiagnosisStatus status = DiagnosisStatus::Unexplained;
  int renders = 0;  // the catalogue's renders
  double seconds = 0;
};

// The ids above, in that order.
std::vector<std::string> catalogueIds();

// Throws InputError naming --min-support for a rule diagnose would refuse.
void validateDiagnosisRule(const DiagnosisRule& rule);

// Renders every applicable entry and ranks it against `image`'s violations (verdict.violating
// must be > 0). `correct` is the scene as drawn (Envelope::asDrawn), what the entries vary
// and are compared with. `reload` may be empty. With fewer violating pixels than
// rule.minSupport nothing is rendered: the status is NotEnoughEvidence and `ranked` is empty.
Diagnosis diagnose(const Scene& scene, const SceneReloader& reload, const EnvelopeOptions& options,
                   const Image& image, const Verdict& verdict, const Image& correct,
                   const DiagnosisRule& rule = {});

// The status line, then one line per ranked entry that explains a violating pixel, at most
// `top`: "100.0% of the violating pixels match 'screen space interpolation' (...): 5234
// pixels, agreeing at 99.8% of the 6012 pixels it changes". With no diagnosis it says why
// (how many pixels there are and how many the rule needs) and shows the closest entries as
// "not a diagnosis".
std::string describe(const Diagnosis& diagnosis, int top = 5);

}  // namespace shadelab::verify
