#pragma once
// Checkpoint files (docs/results.md, "Checkpoints"): a run's complete state, written by the
// archives of core/archive.hpp. Layout: a text line naming the format and its version, the
// product version, then named, typed values, then a 64-bit FNV-1a hash of everything before it.
// A reader refuses another format version, another product version, a damaged file (the hash)
// and any field whose name or type is not the one the code asks for next.
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace si::io {

inline constexpr int kCheckpointFormat = 1;

/// The product version a checkpoint is bound to (PROJECT_VERSION and the source revision).
std::string product_version();

/// A checkpoint that cannot be used: another version, damaged, or not a checkpoint.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace detail {
/// Type tags: the element kind and its size, so a double read as a float is caught.
template <class T>
constexpr std::uint8_t type_tag() {
  if constexpr (std::is_enum_v<T>)
    return type_tag<std::underlying_type_t<T>>();
  else if constexpr (std::is_same_v<T, bool>)
    return 1;
  else if constexpr (std::is_floating_point_v<T>)
    return static_cast<std::uint8_t>(0x20 | sizeof(T));
  else if constexpr (std::is_signed_v<T>)
    return static_cast<std::uint8_t>(0x40 | sizeof(T));
  else
    return static_cast<std::uint8_t>(0x60 | sizeof(T));
}
template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
} // namespace detail

/// Writes a checkpoint: values in order, then finish() (atomic; the previous file is kept as
/// <file>.prev).
class CheckpointWriter {
public:
  static constexpr bool loading = false;
  CheckpointWriter();

  template <class T>
  void operator()(const char* name, const T& v) {
    if constexpr (std::is_same_v<T, std::string>) {
      head(name, 0x80, v.size());
      raw(v.data(), v.size());
    } else if constexpr (detail::is_std_array<T>::value) {
      using E = typename T::value_type;
      if constexpr (detail::is_std_array<E>::value) {
        head(name, static_cast<std::uint8_t>(detail::type_tag<typename E::value_type>() | 0x80),
             v.size() * std::tuple_size_v<E>);
      } else {
        head(name, detail::type_tag<E>(), v.size());
      }
      raw(v.data(), sizeof(T));
    } else if constexpr (requires {
                           v.data();
                           v.size();
                           typename T::value_type;
                         }) {
      using E = typename T::value_type;
      if constexpr (detail::is_std_array<E>::value)
        head(name, static_cast<std::uint8_t>(detail::type_tag<typename E::value_type>() | 0x80),
             v.size() * std::tuple_size_v<E>);
      else
        head(name, detail::type_tag<E>(), v.size());
      raw(v.data(), v.size() * sizeof(E));
    } else {
      static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>, "unsupported checkpoint type");
      head(name, detail::type_tag<T>(), 1);
      raw(&v, sizeof(T));
    }
  }

  /// Writes `file` atomically; an existing `file` becomes `file`.prev first.
  void finish(const std::filesystem::path& file);
  std::size_t bytes() const { return buf_.size(); }

private:
  void head(const char* name, std::uint8_t tag, std::uint64_t count);
  void raw(const void* p, std::size_t n);
  std::vector<char> buf_;
};

/// Reads a checkpoint in the order it was written; CheckpointError on any mismatch.
class CheckpointReader {
public:
  static constexpr bool loading = true;
  explicit CheckpointReader(const std::filesystem::path& file);

  template <class T>
  void operator()(const char* name, T& v) {
    if constexpr (std::is_same_v<T, std::string>) {
      const std::uint64_t n = head(name, 0x80);
      v.assign(take(n), n);
    } else if constexpr (detail::is_std_array<T>::value) {
      using E = typename T::value_type;
      if constexpr (detail::is_std_array<E>::value)
        expect(name, head(name, detail::type_tag<typename E::value_type>() | 0x80),
               v.size() * std::tuple_size_v<E>);
      else
        expect(name, head(name, detail::type_tag<E>()), v.size());
      std::memcpy(v.data(), take(sizeof(T)), sizeof(T));
    } else if constexpr (requires {
                           v.data();
                           v.size();
                           v.resize(0);
                           typename T::value_type;
                         }) {
      using E = typename T::value_type;
      std::uint64_t n = 0;
      if constexpr (detail::is_std_array<E>::value) {
        n = head(name, detail::type_tag<typename E::value_type>() | 0x80);
        if (n % std::tuple_size_v<E>) fail(name, "a partial element");
        n /= std::tuple_size_v<E>;
      } else {
        n = head(name, detail::type_tag<E>());
      }
      v.resize(n);
      if (n) std::memcpy(v.data(), take(n * sizeof(E)), n * sizeof(E));
    } else {
      expect(name, head(name, detail::type_tag<T>()), 1);
      std::memcpy(&v, take(sizeof(T)), sizeof(T));
    }
  }

  /// After the last value: CheckpointError when the file holds more (another version).
  void finish() const;
  const std::filesystem::path& file() const { return file_; }

private:
  std::uint64_t head(const char* name, unsigned tag);
  void expect(const char* name, std::uint64_t got, std::uint64_t want) const;
  const char* take(std::uint64_t n);
  [[noreturn]] void fail(const char* name, const std::string& what) const;
  std::filesystem::path file_;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
};

} // namespace si::io
