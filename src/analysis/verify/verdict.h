// The verdict: an image judged against a conformance envelope (envelope.h). A pixel violates
// when any of its R, G, B values, in 8-bit steps (value * 255), lies outside the envelope's
// admitted codes; its excess is how far outside, in steps. Images of more than 8 bits (16-bit
// PNG, EXR) are judged in the same 8-bit steps: the envelope describes GL's 8-bit colour
// buffer, and a deeper file of it holds the same values.
//
// Exit codes (verify's, like idiff's): 0 conformant (no violating pixel), 1 conformant only
// within the tolerated percentage, 2 not conformant.
//
// What this does not do: explain the violations (catalogue.h does) or read files.
#pragma once

#include <vector>

#include "src/analysis/verify/envelope.h"
#include "src/core/image/image.h"

namespace shadelab::verify {

enum class Outcome { Conformant, WithinTolerance, NotConformant };
const char* outcomeName(Outcome outcome);  // "conformant", "within-tolerance", "not-conformant"
int exitCode(Outcome outcome);             // 0, 1, 2

struct Violation {
  int x = 0, y = 0;               // file rows from the top
  double excess = 0;              // 8-bit steps outside the envelope, worst channel
  int channel = 0;                // 0 R, 1 G, 2 B
  float value = 0;                // the image's value there
  int lowCode = 0, highCode = 0;  // the admitted codes of that channel
};

struct Verdict {
  long pixels = 0, violating = 0;
  double violatingPercent = 0;
  double maxExcess = 0;  // steps
  double tolerancePercent = 0;
  Outcome outcome = Outcome::Conformant;
  std::vector<float> excess;     // per pixel, 0 inside the envelope
  std::vector<Violation> worst;  // the largest excesses, largest first (at most 10)
};

// `image` must have the envelope's size and at least three channels (R, G, B first: callers
// convert with compare::colourChannels). tolerancePercent in [0, 100].
Verdict judge(const Envelope& envelope, const Image& image, double tolerancePercent = 0.0);

// The excess as a one-channel image (steps), for compare::renderHeatmap.
Image excessImage(const Verdict& verdict, int width, int height);

}  // namespace shadelab::verify
