#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace tumble::demos {
namespace {

constexpr int kWidth = 40;
constexpr auto kQuiet = std::chrono::seconds(1);          // runs shorter than this show nothing
constexpr auto kRedraw = std::chrono::milliseconds(100);  // no more often: terminals are slow

}  // namespace

ProgressBar::ProgressBar(std::int64_t total)
    : total_(total), enabled_(total > 0 && isatty(STDERR_FILENO) == 1) {}

void ProgressBar::update(std::int64_t done) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (now - start_ < kQuiet || now - lastDraw_ < kRedraw) return;
  lastDraw_ = now;
  const double fraction = double(done) / double(total_);
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(std::size_t(filled), '=');
  bar.resize(kWidth, ' ');
  std::fprintf(stderr, "\r[%s] %3d%%  step %lld of %lld", bar.c_str(),
               static_cast<int>(100.0 * fraction), static_cast<long long>(done),
               static_cast<long long>(total_));
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r%*s\r", kWidth + 40, "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace tumble::demos
