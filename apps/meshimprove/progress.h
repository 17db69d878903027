// Copyright (c) 2026 The Surface_mesh_improvement developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The progress bar of `meshimprove smooth`: one line on stderr, redrawn in
// place, fed by the library's `callback` named parameter (called after every
// pass and every 16384 vertices). Only on a terminal: when stderr is a pipe or
// a file, or with --quiet, nothing is drawn, so logs and scripts see no
// carriage returns. The line is erased when the run ends, so a terminal shows
// the same summary as a pipe.

#ifndef MESHIMPROVE_PROGRESS_H
#define MESHIMPROVE_PROGRESS_H

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#define MESHIMPROVE_PROGRESS_HAS_ISATTY 1
#endif

namespace meshimprove {

// Whether stderr is a terminal (never, where that cannot be told).
inline bool stderr_is_terminal()
{
#ifdef MESHIMPROVE_PROGRESS_HAS_ISATTY
  return ::isatty(STDERR_FILENO) == 1;
#else
  return false;
#endif
}

class Progress_bar
{
public:
  // Draws nothing unless `enabled`. `passes` is the number of passes asked
  // for, shown next to the share of the work done.
  Progress_bar(bool enabled, std::string label, std::size_t passes)
    : enabled_(enabled), label_(std::move(label)), passes_(passes), start_(std::chrono::steady_clock::now())
  {}
  Progress_bar(const Progress_bar&) = delete;
  Progress_bar& operator=(const Progress_bar&) = delete;
  ~Progress_bar() { finish(); }

  bool enabled() const { return enabled_; }

  // The share of the work done, in [0, 1]; always lets the run go on.
  bool update(double share)
  {
    if(!enabled_) return true;
    share = share < 0 ? 0 : share > 1 ? 1 : share;
    const int permille = int(share * 1000);
    if(permille == last_permille_) return true;
    last_permille_ = permille;
    constexpr int width = 30;
    const int filled = int(share * width + 0.5);
    std::string bar(std::size_t(filled), '#');
    bar.append(std::size_t(width - filled), '-');
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const std::size_t pass = passes_ == 0 ? 0 : (std::min)(passes_, std::size_t(share * double(passes_)) + 1);
    std::fprintf(stderr, "\r%s [%s] %5.1f%%  pass %zu/%zu  %.1f s\x1b[K", label_.c_str(), bar.c_str(), share * 100.0,
                 pass, passes_, seconds);
    std::fflush(stderr);
    drawn_ = true;
    return true;
  }

  // Erases the line, once; the summary comes next.
  void finish()
  {
    if(!drawn_) return;
    std::fputs("\r\x1b[K", stderr);
    std::fflush(stderr);
    drawn_ = false;
  }

private:
  bool enabled_;
  std::string label_;
  std::size_t passes_;
  std::chrono::steady_clock::time_point start_;
  int last_permille_ = -1;
  bool drawn_ = false;
};

} // namespace meshimprove

#endif // MESHIMPROVE_PROGRESS_H
