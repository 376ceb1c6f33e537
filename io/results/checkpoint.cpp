#include "io/results/checkpoint.hpp"

#include "io/case/file_util.hpp"

#include <fmt/core.h>
#include <fstream>
#include <system_error>

#ifndef SI_PRODUCT_VERSION
#define SI_PRODUCT_VERSION "unknown"
#endif

namespace si::io {

namespace {

constexpr const char* kMagic = "SoftImpact checkpoint format ";

std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= 1099511628211ull;
  }
  return h;
}

std::string header_line() {
  return fmt::format("{}{} product {}\n", kMagic, kCheckpointFormat, product_version());
}

} // namespace

std::string product_version() {
  return SI_PRODUCT_VERSION;
}

CheckpointWriter::CheckpointWriter() {
  const std::string h = header_line();
  buf_.assign(h.begin(), h.end());
}

void CheckpointWriter::head(const char* name, std::uint8_t tag, std::uint64_t count) {
  const auto len = static_cast<std::uint16_t>(std::strlen(name));
  raw(&len, sizeof len);
  raw(name, len);
  raw(&tag, 1);
  raw(&count, sizeof count);
}

void CheckpointWriter::raw(const void* p, std::size_t n) {
  const char* c = static_cast<const char*>(p);
  buf_.insert(buf_.end(), c, c + n);
}

void CheckpointWriter::finish(const std::filesystem::path& file) {
  const std::uint64_t h = fnv1a(buf_.data(), buf_.size());
  std::string bytes(buf_.begin(), buf_.end());
  bytes.append(reinterpret_cast<const char*>(&h), sizeof h);
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    std::filesystem::path prev = file;
    prev += ".prev";
    std::filesystem::rename(file, prev, ec);
    if (ec)
      throw FileError("cannot keep the previous checkpoint " + file.string() + ": " + ec.message());
  }
  write_file_atomic(file, bytes);
}

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: cannot open the checkpoint", file.string()));
  buf_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const std::size_t nl = std::string_view(buf_.data(), buf_.size()).find('\n');
  const std::string line =
      nl == std::string_view::npos ? std::string() : std::string(buf_.data(), nl + 1);
  if (line.rfind(kMagic, 0) != 0)
    throw CheckpointError(fmt::format("{}: not a SoftImpact checkpoint", file.string()));
  if (line != header_line())
    throw CheckpointError(fmt::format(
        "{}: written by another version ({}); this is {}: start the run again", file.string(),
        line.substr(std::strlen(kMagic), line.size() - std::strlen(kMagic) - 1),
        header_line().substr(std::strlen(kMagic), header_line().size() - std::strlen(kMagic) - 1)));
  if (buf_.size() < nl + 1 + sizeof(std::uint64_t))
    throw CheckpointError(fmt::format("{}: truncated", file.string()));
  end_ = buf_.size() - sizeof(std::uint64_t);
  std::uint64_t h = 0;
  std::memcpy(&h, buf_.data() + end_, sizeof h);
  if (h != fnv1a(buf_.data(), end_))
    throw CheckpointError(
        fmt::format("{}: damaged (its checksum does not match); the previous checkpoint is "
                    "{}.prev",
                    file.string(), file.filename().string()));
  pos_ = nl + 1;
}

std::uint64_t CheckpointReader::head(const char* name, unsigned tag) {
  std::uint16_t len = 0;
  std::memcpy(&len, take(sizeof len), sizeof len);
  const std::string got(take(len), len);
  if (got != name) fail(name, "found field '" + got + "' instead (another version)");
  std::uint8_t t = 0;
  std::memcpy(&t, take(1), 1);
  if (t != static_cast<std::uint8_t>(tag)) fail(name, "of another type (another version)");
  std::uint64_t count = 0;
  std::memcpy(&count, take(sizeof count), sizeof count);
  return count;
}

void CheckpointReader::expect(const char* name, std::uint64_t got, std::uint64_t want) const {
  if (got != want) fail(name, fmt::format("has {} values, the code expects {}", got, want));
}

const char* CheckpointReader::take(std::uint64_t n) {
  if (n > end_ - pos_) fail("", "ends early (truncated or another version)");
  const char* p = buf_.data() + pos_;
  pos_ += static_cast<std::size_t>(n);
  return p;
}

void CheckpointReader::fail(const char* name, const std::string& what) const {
  throw CheckpointError(fmt::format("{}: field '{}' {}", file_.string(), name, what));
}

void CheckpointReader::finish() const {
  if (pos_ != end_)
    throw CheckpointError(fmt::format("{}: {} bytes left after the last field (another version)",
                                      file_.string(), end_ - pos_));
}

} // namespace si::io
