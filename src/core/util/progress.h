// A progress bar on stderr for long work: the fraction done, the time so far and, once a unit
// is done, the estimated time left; an optional note after it (a suite run's failures so far).
// Thread-safe: workers call advance() and setNote() from any thread.
//
// When it draws is its pacing, chosen by the SHADELAB_PROGRESS environment variable:
//   auto    (the default) only when stderr is a terminal and the work has already taken about
//           a second, at most ten redraws a second: short runs and logs stay quiet;
//   always  from the first unit, on any stderr, whenever the whole percentage moves: on a
//           terminal the line redraws in place, elsewhere (a CI log, a test) each redraw is a
//           line of its own, so the bar follows the work units and never the clock;
//   never   not at all.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace shadelab {

enum class ProgressPacing { Auto, Always, Never };

class ProgressBar {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  // SHADELAB_PROGRESS's pacing (auto when unset); an unknown value is a usage error (InputError).
  static ProgressPacing environmentPacing();

  ProgressBar(std::string label, std::int64_t total);
  // For tests and callers with their own stream: the pacing, the stream (its terminal-ness
  // decides Auto and the redraw style) and the clock Auto's second and redraw rate are read from.
  ProgressBar(std::string label, std::int64_t total, ProgressPacing pacing, std::FILE* out,
              Clock clock = std::chrono::steady_clock::now);
  ~ProgressBar();  // finishes the line if anything was drawn
  void advance(std::int64_t n = 1);
  void done();
  // Text drawn after the bar from the next draw on ("3 failures").
  void setNote(std::string note);
  // The units advanced so far (for callers that check their own accounting).
  std::int64_t value() const { return value_.load(std::memory_order_relaxed); }

 private:
  void draw(std::int64_t value, bool final);
  std::string label_;
  std::int64_t total_;
  ProgressPacing pacing_;
  std::FILE* out_;
  Clock clock_;
  bool terminal_;
  std::atomic<std::int64_t> value_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  int lastPercent_ = -1;
  std::mutex mutex_;
  std::mutex noteMutex_;
  std::string note_;
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace shadelab
