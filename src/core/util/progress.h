// A progress bar on stderr for long work. It draws only when stderr is a terminal and the work
// has already taken about a second, so short runs and logs stay quiet. Thread-safe: workers
// call advance() from any thread.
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
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace shadelab
