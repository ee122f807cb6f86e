// Little-endian byte writing and bounds-checked reading for the maps' binary forms.
#ifndef FOOTHOLD_CORE_COMMON_BYTE_IO_H_
#define FOOTHOLD_CORE_COMMON_BYTE_IO_H_

#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace foothold {

class ByteWriter {
 public:
  void U8(uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void U32(uint32_t v) {
    for (int b = 0; b < 4; ++b) U8(static_cast<uint8_t>(v >> (8 * b)));
  }
  void U64(uint64_t v) {
    for (int b = 0; b < 8; ++b) U8(static_cast<uint8_t>(v >> (8 * b)));
  }
  void F64(double v) { U64(std::bit_cast<uint64_t>(v)); }
  void F32(float v) { U32(std::bit_cast<uint32_t>(v)); }
  void Raw(std::string_view raw) { bytes_.append(raw); }

  const std::string& bytes() const { return bytes_; }
  std::string Take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

// Every read checks the remaining length; after the first failure all reads fail.
class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

  bool U8(uint8_t& v) {
    if (!Need(1)) return false;
    v = static_cast<uint8_t>(bytes_[pos_++]);
    return true;
  }
  bool U32(uint32_t& v) {
    if (!Need(4)) return false;
    v = 0;
    for (int b = 0; b < 4; ++b) v |= uint32_t{static_cast<uint8_t>(bytes_[pos_++])} << (8 * b);
    return true;
  }
  bool U64(uint64_t& v) {
    if (!Need(8)) return false;
    v = 0;
    for (int b = 0; b < 8; ++b) v |= uint64_t{static_cast<uint8_t>(bytes_[pos_++])} << (8 * b);
    return true;
  }
  bool F64(double& v) {
    uint64_t bits = 0;
    if (!U64(bits)) return false;
    v = std::bit_cast<double>(bits);
    return true;
  }
  bool F32(float& v) {
    uint32_t bits = 0;
    if (!U32(bits)) return false;
    v = std::bit_cast<float>(bits);
    return true;
  }
  bool Raw(size_t n, std::string_view& out) {
    if (!Need(n)) return false;
    out = bytes_.substr(pos_, n);
    pos_ += n;
    return true;
  }

  size_t remaining() const { return bytes_.size() - pos_; }
  size_t position() const { return pos_; }

 private:
  bool Need(size_t n) {
    if (failed_ || bytes_.size() - pos_ < n) {
      failed_ = true;
      return false;
    }
    return true;
  }
  std::string_view bytes_;
  size_t pos_ = 0;
  bool failed_ = false;
};

// FNV-1a, 64 bit: detects accidental corruption of a stored map (not an adversary).
inline uint64_t Fnv1a64(std::string_view bytes) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (char c : bytes) {
    hash ^= static_cast<uint8_t>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace foothold

#endif  // FOOTHOLD_CORE_COMMON_BYTE_IO_H_
