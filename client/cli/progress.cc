#include "progress.h"

#include <unistd.h>

#include <cstdio>

#include "foothold/client.h"

namespace foothold::cli {

ProgressBar::ProgressBar(std::string label) : label_(std::move(label)), tty_(::isatty(2) == 1) {}

void ProgressBar::Update(const v1::MapRecord& record) {
  if (!tty_) return;
  const int permille = static_cast<int>(record.progress() * 1000);
  if (permille == last_permille_ && drawn_) return;
  last_permille_ = permille;
  constexpr int kWidth = 30;
  const int filled = permille * kWidth / 1000;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%% %-9s", label_.c_str(), bar.c_str(), permille / 10.0,
               MapStateName(record.state()).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::Done() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace foothold::cli
