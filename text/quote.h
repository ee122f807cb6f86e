// Quoting text that came from a user (names, keys, file contents) into error messages and log
// lines, bounded: a 7 MB surface name must not become a 7 MB log line or an error too big for
// gRPC's metadata. Every place that echoes user text uses QuoteText; every status that leaves
// the server passes BoundMessage.
//
// Header-only and standard C++ only, so that the CLI (which links only the proto and the
// client library) uses the same helper as the core and the server.
#ifndef FOOTHOLD_TEXT_QUOTE_H_
#define FOOTHOLD_TEXT_QUOTE_H_

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

namespace foothold {

// Characters of user text an error or log line shows; the rest is summarised by its length.
inline constexpr std::size_t kQuoteMaxChars = 80;
// Bytes of one status message the server sends or logs (gRPC's default metadata limit is 8 KiB).
inline constexpr std::size_t kMaxMessageBytes = 2048;

namespace quote_internal {

// Length of the valid UTF-8 sequence starting at text[i], or 0 if none starts there.
inline std::size_t Utf8Length(std::string_view text, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(text[i]);
  std::size_t extra = 0;
  unsigned int code = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    extra = 1;
    code = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    code = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    code = c & 0x07;
  } else {
    return 0;
  }
  if (i + extra >= text.size()) return 0;  // the sequence is cut off
  for (std::size_t k = 1; k <= extra; ++k) {
    const unsigned char d = static_cast<unsigned char>(text[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    code = (code << 6) | (d & 0x3F);
  }
  static constexpr unsigned int kMin[] = {0, 0x80, 0x800, 0x10000};
  if (code < kMin[extra] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return 0;
  return extra + 1;
}

inline void AppendHex(std::string& out, unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", c);
  out += buf;
}

}  // namespace quote_internal

// Where `text` stops being UTF-8 (overlong forms, surrogates and cut sequences are not): the
// offset of the first byte that starts no valid sequence, or npos when all of it is UTF-8.
inline std::size_t FirstNonUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = quote_internal::Utf8Length(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

inline bool IsUtf8(std::string_view text) { return FirstNonUtf8(text) == std::string_view::npos; }

// 'text' in single quotes, at most `max_chars` characters of it: control characters, quotes,
// backslashes and bytes that are not UTF-8 escaped (\x07, \', \\), so the result is always
// printable UTF-8 on one line. Longer text ends in "..." and its length: 'abc...' (7340032 bytes).
inline std::string QuoteText(std::string_view text, std::size_t max_chars = kQuoteMaxChars) {
  std::string out = "'";
  std::size_t i = 0, shown = 0;
  while (i < text.size() && shown < max_chars) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = quote_internal::Utf8Length(text, i);
    if (n == 0 || c < 0x20 || c == 0x7f) {
      quote_internal::AppendHex(out, c);
      i += 1;
    } else if (c == '\'' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
      i += 1;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
    ++shown;
  }
  out += i < text.size() ? "...' (" + std::to_string(text.size()) + " bytes)" : "'";
  return out;
}

// `message` if it is at most `max_bytes` long, else cut at a UTF-8 boundary and marked:
// "... [cut: 9000 bytes]". For messages already built (safety net at the edge of the server).
inline std::string BoundMessage(std::string_view message,
                                std::size_t max_bytes = kMaxMessageBytes) {
  if (message.size() <= max_bytes) return std::string(message);
  std::size_t end = 0;
  while (end < message.size()) {
    const std::size_t n = quote_internal::Utf8Length(message, end);
    const std::size_t step = n == 0 ? 1 : n;
    if (end + step > max_bytes) break;
    end += step;
  }
  std::string out;
  for (std::size_t i = 0; i < end;) {  // drop broken bytes: the result must stay UTF-8
    const std::size_t n = quote_internal::Utf8Length(message, i);
    if (n == 0) {
      out += '?';
      i += 1;
    } else {
      out.append(message.substr(i, n));
      i += n;
    }
  }
  return out + "... [cut: " + std::to_string(message.size()) + " bytes]";
}

// The same for any string type with data() and size() (absl::string_view, which is not
// std::string_view in every absl build).
template <typename S,
          typename = decltype(std::declval<const S&>().data() + std::declval<const S&>().size())>
std::string QuoteText(const S& text, std::size_t max_chars = kQuoteMaxChars) {
  return QuoteText(std::string_view(text.data(), text.size()), max_chars);
}
template <typename S,
          typename = decltype(std::declval<const S&>().data() + std::declval<const S&>().size())>
std::string BoundMessage(const S& message, std::size_t max_bytes = kMaxMessageBytes) {
  return BoundMessage(std::string_view(message.data(), message.size()), max_bytes);
}

}  // namespace foothold

#endif  // FOOTHOLD_TEXT_QUOTE_H_
