#include "src/core/util/progress.h"

#include <unistd.h>

#include <cstdio>

namespace shadelab {

ProgressBar::ProgressBar(std::string label, std::int64_t total)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_),
      enabled_(::isatty(STDERR_FILENO) != 0) {}

ProgressBar::~ProgressBar() {
  done();
}

void ProgressBar::advance(std::int64_t n) {
  const std::int64_t v = value_.fetch_add(n, std::memory_order_relaxed) + n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  if (now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(v, false);
}

void ProgressBar::done() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (drawn_) draw(total_, true);
}

void ProgressBar::setNote(std::string note) {
  std::lock_guard lock(noteMutex_);
  note_ = std::move(note);
}

void ProgressBar::draw(std::int64_t value, bool final) {
  constexpr int kWidth = 40;
  const double f = value >= total_ ? 1.0 : double(value) / double(total_);
  const int filled = int(f * kWidth);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::string eta;
  if (!final && value > 0 && value < total_) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, ", ETA %.0fs", seconds * double(total_ - value) / double(value));
    eta = buffer;
  }
  std::string note;
  {
    std::lock_guard lock(noteMutex_);
    if (!note_.empty()) note = ", " + note_;
  }
  // \033[K clears what a longer line drew before.
  std::fprintf(stderr, "\r%s [%s] %3d%% %.1fs%s%s\033[K%s", label_.c_str(), bar.c_str(), int(f * 100 + 0.5),
               seconds, eta.c_str(), note.c_str(), final ? "\n" : "");
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace shadelab
