// A one-line progress bar for map builds, drawn on stderr only when it is a terminal.
#ifndef FOOTHOLD_CLIENT_CLI_PROGRESS_H_
#define FOOTHOLD_CLIENT_CLI_PROGRESS_H_

#include <string>

#include "foothold/v1/maps.pb.h"

namespace foothold::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  void Update(const v1::MapRecord& record);
  // Ends the line (if one was drawn).
  void Done();

 private:
  std::string label_;
  bool tty_;
  bool drawn_ = false;
  int last_permille_ = -1;
};

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_PROGRESS_H_
