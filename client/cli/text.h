// Checks on text and files before they go on the wire: protobuf strings must be UTF-8 (it
// rejects anything else with an unhelpful error), and a path must name a readable file.
#ifndef FOOTHOLD_CLIENT_CLI_TEXT_H_
#define FOOTHOLD_CLIENT_CLI_TEXT_H_

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace foothold::cli {

bool IsUtf8(std::string_view text);

// A path in a message: quoted (text/quote.h), up to kMaxPathChars characters of it.
inline constexpr std::size_t kMaxPathChars = 200;
std::string QuotePath(const std::string& path);

// OK if `path` is a regular file (or something readable like a pipe) we can open; otherwise
// NotFound / InvalidArgument naming the path ("... is a directory").
absl::Status CheckInputFile(const std::string& path);

// The whole of an input file of at most `max_bytes`, read no further than that (`foothold
// surfaces add /dev/zero` read forever): CheckInputFile's errors, or InvalidArgument
// "<what> <path> is over N MiB" / "... is empty" / "... is not UTF-8 text".
absl::StatusOr<std::string> ReadInputFile(const std::string& what, const std::string& path,
                                          std::size_t max_bytes);

// One line of at most `max_bytes` (without its newline, a '\r' before it kept), read no
// further than max_bytes + 1 bytes.
enum class LineRead { kLine, kEnd, kTooLong };
LineRead ReadLine(std::istream& in, std::string& line, std::size_t max_bytes);

}  // namespace foothold::cli

#endif  // FOOTHOLD_CLIENT_CLI_TEXT_H_
