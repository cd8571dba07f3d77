// A pairwise (all-pairs, strength 2) covering design: rows of values, one per axis, such that
// every pair of values of every two axes appears together in at least one row. Built by the
// in-parameter-order greedy of IPOG (Lei and Tai, "In-Parameter-Order: a test generation
// strategy for pairwise testing", 1998): the first two axes in full, then each further axis
// extended horizontally (each row takes the value covering the most uncovered pairs) and
// vertically (new rows for the pairs still uncovered). It uses no randomness: ties go to the
// smallest value and the smallest row, so the same axes always give the same rows.
//
// What it does not do: constraints between values (an axis's values must all combine with
// every other axis's), strengths above 2, or minimality (greedy designs are near, not at, the
// lower bound of the two largest axes' product).
#pragma once

#include <string>
#include <vector>

namespace shadelab::suite {

// One row: a value index in [0, sizes[a]) for every axis a.
using DesignRow = std::vector<int>;

// The rows covering every pair; `axisSizes` are the number of values of each axis, each >= 1.
// With fewer than two axes: the values of the one axis (or one empty row). Axes are taken
// largest first internally, which keeps the design small; the rows list them in the given order.
std::vector<DesignRow> pairwiseDesign(const std::vector<int>& axisSizes);

struct ValuePair {
  int axisA = 0, valueA = 0;  // axisA < axisB
  int axisB = 0, valueB = 0;
};

// Every pair of values of two different axes that no row holds, ordered by axes then values.
// SHADELAB_CHECKs that every row has one valid value per axis.
std::vector<ValuePair> uncoveredPairs(const std::vector<int>& axisSizes, const std::vector<DesignRow>& rows);

// "axis 2 = 1 with axis 5 = 0", for messages.
std::string describePair(const ValuePair& pair);

}  // namespace shadelab::suite
