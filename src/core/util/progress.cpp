#include "src/core/util/progress.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "src/core/util/error.h"

namespace shadelab {

ProgressPacing ProgressBar::environmentPacing() {
  const char* value = std::getenv("SHADELAB_PROGRESS");
  if (value == nullptr || *value == '\0' || std::strcmp(value, "auto") == 0) return ProgressPacing::Auto;
  if (std::strcmp(value, "always") == 0) return ProgressPacing::Always;
  if (std::strcmp(value, "never") == 0) return ProgressPacing::Never;
  throw InputError(
      "", "SHADELAB_PROGRESS",
      "'" + std::string(value) + "' is not a pacing of the progress bar; use auto, always or never");
}

ProgressBar::ProgressBar(std::string label, std::int64_t total)
    : ProgressBar(std::move(label), total, environmentPacing(), stderr) {}

ProgressBar::ProgressBar(std::string label, std::int64_t total, ProgressPacing pacing, std::FILE* out,
                         Clock clock)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      pacing_(pacing),
      out_(out),
      clock_(std::move(clock)),
      terminal_(::isatty(::fileno(out)) != 0),
      start_(clock_()),
      lastDraw_(start_) {
  if (pacing_ == ProgressPacing::Auto && !terminal_) pacing_ = ProgressPacing::Never;
}

ProgressBar::~ProgressBar() {
  done();
}

void ProgressBar::advance(std::int64_t n) {
  value_.fetch_add(n, std::memory_order_relaxed);
  if (pacing_ == ProgressPacing::Never) return;
  if (pacing_ == ProgressPacing::Always) {
    // Every move of the whole percentage is drawn, in order: the value is read under the lock,
    // so a later draw never shows less than an earlier one.
    std::lock_guard lock(mutex_);
    if (finished_) return;
    const std::int64_t v = value_.load(std::memory_order_relaxed);
    const int percent = int(100 * (v >= total_ ? 1.0 : double(v) / double(total_)) + 0.5);
    if (percent == lastPercent_) return;
    draw(v, false);
    return;
  }
  const auto now = clock_();
  if (now - start_ < std::chrono::seconds(1)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100)) return;
  lastDraw_ = now;
  draw(value_.load(std::memory_order_relaxed), false);
}

void ProgressBar::done() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  // A log's last line may already say 100%; a terminal's line still needs its newline.
  if (drawn_ && (terminal_ || lastPercent_ != 100)) draw(total_, true);
}

void ProgressBar::setNote(std::string note) {
  std::lock_guard lock(noteMutex_);
  note_ = std::move(note);
}

void ProgressBar::draw(std::int64_t value, bool final) {
  constexpr int kWidth = 40;
  const double f = value >= total_ ? 1.0 : double(value) / double(total_);
  const int filled = int(f * kWidth);
  const int percent = int(f * 100 + 0.5);
  const double seconds = std::chrono::duration<double>(clock_() - start_).count();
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
  if (terminal_)  // redrawn in place; \033[K clears what a longer line drew before
    std::fprintf(out_, "\r%s [%s] %3d%% %.1fs%s%s\033[K%s", label_.c_str(), bar.c_str(), percent, seconds,
                 eta.c_str(), note.c_str(), final ? "\n" : "");
  else  // a log: one line per redraw (only the Always pacing draws here)
    std::fprintf(out_, "%s [%s] %3d%% %.1fs%s%s\n", label_.c_str(), bar.c_str(), percent, seconds,
                 eta.c_str(), note.c_str());
  std::fflush(out_);
  lastPercent_ = percent;
  drawn_ = true;
}

}  // namespace shadelab
