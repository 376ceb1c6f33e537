// libFuzzer target: material file text into the null-material and MAT 58 readers (through a
// file in the build tree, as the readers take paths). Each input is read by both readers; it is
// either a material or an InputError, never another exception, a crash or a sanitizer report.
#include "core/error.hpp"
#include "io/case/material_file.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string file = "fuzz_material_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    (void)si::io::load_null_material(file);
  } catch (const si::InputError&) {
  }
  try {
    (void)si::io::load_fabric58(file);
  } catch (const si::InputError&) {
  }
  return 0;
}
