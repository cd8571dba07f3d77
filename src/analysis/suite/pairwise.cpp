#include "src/analysis/suite/pairwise.h"

#include <algorithm>
#include <numeric>

#include "src/core/util/check.h"

namespace shadelab::suite {

namespace {

constexpr int kUnset = -1;  // a row's value not chosen yet (IPOG's "don't care")

// covered[a][b] for axes a < b: a flag per (value of a, value of b).
class PairTable {
 public:
  explicit PairTable(const std::vector<int>& sizes) : sizes_(sizes), flags_(sizes.size()) {
    for (std::size_t b = 0; b < sizes.size(); ++b) {
      flags_[b].resize(b);
      for (std::size_t a = 0; a < b; ++a) flags_[b][a].assign(std::size_t(sizes[a]) * sizes[b], 0);
    }
  }
  // a < b
  bool covered(int a, int va, int b, int vb) const { return flags_[b][a][index(a, va, b, vb)] != 0; }
  void cover(int a, int va, int b, int vb) { flags_[b][a][index(a, va, b, vb)] = 1; }
  // Marks every pair of axis b (and a lower axis) the row holds.
  void coverRow(const DesignRow& row, int b) {
    for (int a = 0; a < b; ++a)
      if (row[a] != kUnset && row[b] != kUnset) cover(a, row[a], b, row[b]);
  }

 private:
  std::size_t index(int a, int va, int /*b*/, int vb) const { return std::size_t(vb) * sizes_[a] + va; }
  std::vector<int> sizes_;
  std::vector<std::vector<std::vector<char>>> flags_;
};

// The IPOG design over axes in the order given (the caller orders them).
std::vector<DesignRow> ipog(const std::vector<int>& sizes) {
  const int n = int(sizes.size());
  std::vector<DesignRow> rows;
  for (int v0 = 0; v0 < sizes[0]; ++v0)
    for (int v1 = 0; v1 < sizes[1]; ++v1) {
      DesignRow row(n, kUnset);
      row[0] = v0;
      row[1] = v1;
      rows.push_back(row);
    }
  PairTable table(sizes);
  for (const DesignRow& row : rows) table.coverRow(row, 1);

  for (int k = 2; k < n; ++k) {
    // Horizontal growth: each existing row takes the value of axis k that covers the most
    // pairs with the axes before it not yet covered.
    for (DesignRow& row : rows) {
      int best = 0, bestGain = -1;
      for (int v = 0; v < sizes[k]; ++v) {
        int gain = 0;
        for (int a = 0; a < k; ++a)
          if (row[a] != kUnset && !table.covered(a, row[a], k, v)) ++gain;
        if (gain > bestGain) {
          bestGain = gain;
          best = v;
        }
      }
      row[k] = best;
      table.coverRow(row, k);
    }
    // Vertical growth: each pair still uncovered goes into a row that leaves its earlier axis
    // open and already has its value of axis k, else into a new row.
    const std::size_t grown = rows.size();
    for (int a = 0; a < k; ++a)
      for (int va = 0; va < sizes[a]; ++va)
        for (int vk = 0; vk < sizes[k]; ++vk) {
          if (table.covered(a, va, k, vk)) continue;
          DesignRow* target = nullptr;
          for (std::size_t r = grown; r < rows.size() && !target; ++r)
            if (rows[r][a] == kUnset && rows[r][k] == vk) target = &rows[r];
          if (!target) {
            rows.emplace_back(n, kUnset);
            target = &rows.back();
            (*target)[k] = vk;
          }
          (*target)[a] = va;
          table.coverRow(*target, k);
        }
  }
  // What no pair needed: spread over the values (by row) rather than all the first value.
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int a = 0; a < n; ++a)
      if (rows[r][a] == kUnset) rows[r][a] = int(r % std::size_t(sizes[a]));
  return rows;
}

}  // namespace

std::vector<DesignRow> pairwiseDesign(const std::vector<int>& axisSizes) {
  for (int s : axisSizes) SHADELAB_CHECK_GE(s, 1);
  const int n = int(axisSizes.size());
  if (n == 0) return {DesignRow()};
  if (n == 1) {
    std::vector<DesignRow> rows;
    for (int v = 0; v < axisSizes[0]; ++v) rows.push_back({v});
    return rows;
  }
  // Largest axes first (stable, so equal sizes keep their order): the first two axes' full
  // product is the lower bound, and IPOG extends it with few new rows.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return axisSizes[x] > axisSizes[y]; });
  std::vector<int> sorted(n);
  for (int i = 0; i < n; ++i) sorted[i] = axisSizes[order[i]];
  const std::vector<DesignRow> internal = ipog(sorted);
  std::vector<DesignRow> rows;
  rows.reserve(internal.size());
  for (const DesignRow& in : internal) {
    DesignRow row(n);
    for (int i = 0; i < n; ++i) row[order[i]] = in[i];
    rows.push_back(row);
  }
  return rows;
}

std::vector<ValuePair> uncoveredPairs(const std::vector<int>& axisSizes, const std::vector<DesignRow>& rows) {
  const int n = int(axisSizes.size());
  PairTable table(axisSizes);
  for (const DesignRow& row : rows) {
    SHADELAB_CHECK_EQ(int(row.size()), n);
    for (int a = 0; a < n; ++a) {
      SHADELAB_CHECK_GE(row[a], 0);
      SHADELAB_CHECK_LT(row[a], axisSizes[a]);
    }
    for (int b = 1; b < n; ++b) table.coverRow(row, b);
  }
  std::vector<ValuePair> missing;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int va = 0; va < axisSizes[a]; ++va)
        for (int vb = 0; vb < axisSizes[b]; ++vb)
          if (!table.covered(a, va, b, vb)) missing.push_back({a, va, b, vb});
  return missing;
}

std::string describePair(const ValuePair& p) {
  return "axis " + std::to_string(p.axisA) + " = " + std::to_string(p.valueA) + " with axis " +
         std::to_string(p.axisB) + " = " + std::to_string(p.valueB);
}

}  // namespace shadelab::suite
