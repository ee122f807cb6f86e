#include "text.h"
#include "core/common/quote.h"

#include <filesystem>
#include <fstream>

namespace foothold::cli {

bool IsUtf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    int extra = 0;
    unsigned int code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1;
      code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2;
      code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3;
      code = c & 0x07;
    } else {
      return false;
    }
    if (i + extra >= text.size()) return false;  // truncated sequence
    for (int k = 1; k <= extra; ++k) {
      const unsigned char d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      code = (code << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8 either.
    static constexpr unsigned int kMin[] = {0, 0x80, 0x800, 0x10000};
    if (code < kMin[extra] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return false;
    i += extra + 1;
  }
  return true;
}

std::string QuotePath(const std::string& path) { return QuoteText(path, kMaxPathChars); }

absl::Status CheckInputFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return absl::NotFoundError("cannot read " + QuotePath(path) + ": no such file");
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
