#include "text.h"

#include <filesystem>
#include <fstream>

#include "text/quote.h"

namespace foothold::cli {

bool IsUtf8(std::string_view text) { return foothold::IsUtf8(text); }

std::string QuotePath(const std::string& path) { return QuoteText(path, kMaxPathChars); }

absl::Status CheckInputFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return absl::NotFoundError("cannot read " + QuotePath(path) + ": no such file");
  if (std::filesystem::is_directory(status)) {
    return absl::InvalidArgumentError(QuotePath(path) + " is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError("cannot read " + QuotePath(path) + ": permission denied");
  return absl::OkStatus();
}

absl::StatusOr<std::string> ReadInputFile(const std::string& what, const std::string& path,
                                          std::size_t max_bytes) {
  if (absl::Status readable = CheckInputFile(path); !readable.ok()) return readable;
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError("cannot read " + what + QuotePath(path));
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  const std::string named = what + QuotePath(path);
  if (text.size() > max_bytes) {
    return absl::InvalidArgumentError(named + " is over " + std::to_string(max_bytes >> 20) +
                                      " MiB; larger inputs are refused");
  }
  if (text.empty()) return absl::InvalidArgumentError(named + " is empty");
  if (!IsUtf8(text)) return absl::InvalidArgumentError(named + " is not UTF-8 text");
  return text;
}

LineRead ReadLine(std::istream& in, std::string& line, std::size_t max_bytes) {
  line.clear();
  std::streambuf* buf = in.rdbuf();
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return line.empty() ? LineRead::kEnd : LineRead::kLine;
    }
    if (c == '\n') return LineRead::kLine;
    if (line.size() >= max_bytes) return LineRead::kTooLong;
    line.push_back(static_cast<char>(c));
  }
}

}  // namespace foothold::cli
