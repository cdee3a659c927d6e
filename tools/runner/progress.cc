#include "tools/runner/progress.h"

#include <algorithm>
#include <unistd.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace bifurc {

Progress::Progress(std::string label, size_t total, std::string unit, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), enabled_(enabled),
      t0_(std::chrono::steady_clock::now()), last_(t0_) {
  // Tests print every update (BIFURC_PROGRESS_INTERVAL_S=0) instead of waiting a second.
  if (const char* v = std::getenv("BIFURC_PROGRESS_INTERVAL_S")) interval_s_ = std::atof(v);
}

Progress::~Progress() { Finish(); }

bool Progress::Wanted(bool quiet) { return !quiet && ::isatty(2); }

std::string Progress::Line(size_t done, double elapsed_s) const {
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0;
  std::ostringstream line;
  line << label_ << " " << offset_ + done;
  if (total_ > 0) line << "/" << total_;
  if (!unit_.empty()) line << " " << unit_;
  line << suffix_ << ", " << std::fixed << std::setprecision(1) << elapsed_s << " s elapsed";
  if (total_ > 0 && rate > 0) {
    const size_t left = total_ > offset_ + done ? total_ - offset_ - done : 0;
    line << ", " << std::setprecision(1) << left / rate << " s left";
  }
  return line.str();
}

void Progress::Print(bool final_line) {
  const auto now = std::chrono::steady_clock::now();
  const double el = std::chrono::duration<double>(now - t0_).count();
  // Padding clears what a longer previous line left on the terminal.
  std::cerr << "\r" << std::left << std::setw(60) << Line(done_, el) << (final_line ? "\n" : "")
            << std::flush;
  printed_ = true;
  last_ = now;
}

void Progress::Update(size_t done) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  // Several threads report counts they took in order but may deliver out of order (frame 12
  // before 11): the count shown only grows.
  done_ = std::max(done_, done);
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() >= interval_s_) Print(false);
}

void Progress::Add(size_t n) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() >= interval_s_) Print(false);
}

void Progress::Finish(bool always) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (printed_ || always) Print(true);
}

}  // namespace bifurc

namespace bifurc {

void StageProgress::Report(const std::string& stage, size_t done, size_t total) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!current_ || stage != stage_) {
    if (current_) current_->Finish();
    stage_ = stage;
    current_ = std::make_unique<Progress>(command_ + " " + stage, total, "", true);
  }
  current_->Update(done);
}

void StageProgress::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (current_) current_->Finish();
  current_.reset();
}

}  // namespace bifurc
