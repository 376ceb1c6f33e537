#pragma once
// Archives for the tests of visit_fields (core/archive.hpp): ByteWriter appends each field's name
// and bytes to a buffer, ByteReader reads them back (loading) and throws std::runtime_error when
// a name differs from the one the code expects, or the buffer ends early. Header only: the shell
// and coupling tests both include it.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace si::archive_test {

/// The value types the archive contract lists: arithmetic and enums, std::array of those.
template <class T>
inline constexpr bool is_scalar_v = std::is_arithmetic_v<T> || std::is_enum_v<T>;
template <class T>
struct is_flat : std::bool_constant<is_scalar_v<T>> {};
template <class T, std::size_t N>
struct is_flat<std::array<T, N>> : std::bool_constant<is_scalar_v<T>> {};
template <class T>
concept Flat = is_flat<T>::value && !std::is_same_v<T, bool>;

class ByteWriter {
public:
  static constexpr bool loading = false;
  template <class T>
  void operator()(const char* name, const T& value) {
    names.emplace_back(name);
    put_string(names.back());
    put(value);
  }
  std::vector<std::byte> bytes;
  std::vector<std::string> names; ///< the fields in the order written

private:
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::byte*>(p);
    bytes.insert(bytes.end(), b, b + n);
  }
  void put_size(std::size_t n) {
    const std::uint64_t v = n;
    raw(&v, sizeof v);
  }
  void put_string(const std::string& s) { put_size(s.size()), raw(s.data(), s.size()); }
  template <Flat T>
  void put(const T& v) {
    raw(&v, sizeof v);
  }
  void put(bool b) { put(static_cast<std::uint8_t>(b)); }
  template <Flat T>
  void put(const std::vector<T>& v) {
    put_size(v.size()), raw(v.data(), v.size() * sizeof(T));
  }
  void put(const std::vector<bool>& v) {
    put_size(v.size());
    for (bool b : v) put(b);
  }
  void put(const std::string& s) { put_string(s); }
};

class ByteReader {
public:
  static constexpr bool loading = true;
  explicit ByteReader(std::span<const std::byte> bytes) : bytes_(bytes) {}
  template <class T>
  void operator()(const char* name, T& value) {
    const std::string found = get_string();
    if (found != name)
      throw std::runtime_error("archive: field '" + found + "' where '" + name + "' is expected");
    get(value);
  }
  bool at_end() const { return pos_ == bytes_.size(); }

private:
  void raw(void* p, std::size_t n) {
    if (n > bytes_.size() - pos_) throw std::runtime_error("archive: the buffer ends early");
    if (n > 0) std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  std::size_t get_size() {
    std::uint64_t v = 0;
    raw(&v, sizeof v);
    if (v > bytes_.size() - pos_) throw std::runtime_error("archive: a length beyond the buffer");
    return static_cast<std::size_t>(v);
  }
  std::string get_string() {
    std::string s(get_size(), '\0');
    raw(s.data(), s.size());
    return s;
  }
  template <Flat T>
  void get(T& v) {
    raw(&v, sizeof v);
  }
  void get(bool& b) {
    std::uint8_t c = 0;
    get(c);
    if (c > 1) throw std::runtime_error("archive: a bool that is neither 0 nor 1");
    b = c == 1;
  }
  template <Flat T>
  void get(std::vector<T>& v) {
    const std::size_t n = get_size();
    if (n > (bytes_.size() - pos_) / sizeof(T))
      throw std::runtime_error("archive: a length beyond the buffer");
    v.resize(n);
    raw(v.data(), n * sizeof(T));
  }
  void get(std::vector<bool>& v) {
    v.assign(get_size(), false);
    for (std::size_t i = 0; i < v.size(); ++i) {
      bool b = false;
      get(b);
      v[i] = b;
    }
  }
  void get(std::string& s) { s = get_string(); }

  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
};

/// Writes `snap` with ByteWriter (visit_fields found by argument-dependent lookup).
template <class S>
ByteWriter write_bytes(const S& snap) {
  ByteWriter w;
  visit_fields(w, snap);
  return w;
}

/// Reads `snap` back from `bytes`; throws std::runtime_error when bytes are left over too.
template <class S>
void read_bytes(std::span<const std::byte> bytes, S& snap) {
  ByteReader r(bytes);
  visit_fields(r, snap);
  if (!r.at_end()) throw std::runtime_error("archive: bytes left after the last field");
}

/// Offset in `bytes` of the value of the first field named `name` (just after its name), or -1.
inline std::ptrdiff_t field_offset(const std::vector<std::byte>& bytes, const std::string& name) {
  std::vector<std::byte> key(sizeof(std::uint64_t) + name.size());
  const std::uint64_t n = name.size();
  std::memcpy(key.data(), &n, sizeof n);
  std::memcpy(key.data() + sizeof n, name.data(), name.size());
  const auto at = std::search(bytes.begin(), bytes.end(), key.begin(), key.end());
  return at == bytes.end() ? -1 : (at - bytes.begin()) + static_cast<std::ptrdiff_t>(key.size());
}

/// Changes the last letter of the field name `name` in `bytes`, as a file of another version
/// would have it; returns false when there is no such field.
inline bool rename_field(std::vector<std::byte>& bytes, const std::string& name) {
  const std::ptrdiff_t at = field_offset(bytes, name);
  if (at < 0 || name.empty()) return false;
  std::byte& last = bytes[static_cast<std::size_t>(at - 1)];
  last = last == std::byte{'X'} ? std::byte{'Y'} : std::byte{'X'};
  return true;
}

} // namespace si::archive_test
