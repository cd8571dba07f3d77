// A progress bar on stderr for long work: the fraction done, the time so far and, once a unit
// is done, the estimated time left; an optional note after it (a suite run's failures so far).
// It draws only when stderr is a terminal and the work has already taken about a second, so
// short runs and logs stay quiet. Thread-safe: workers call advance() and setNote() from any
// thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace shadelab {

class ProgressBar {
 public:
  ProgressBar(std::string label, std::int64_t total);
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
  std::atomic<std::int64_t> value_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point lastDraw_;
  std::mutex mutex_;
  std::mutex noteMutex_;
  std::string note_;
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace shadelab
