// libFuzzer target: case text into the case reader (and, through the inline material tables of
// resolved cases, the material readers). A case either loads, and then writes a case_to_toml
// that reads back to the same text, or is an InputError; anything else (another exception, a
// crash, a sanitizer report, a hang) is a finding. Build and run: scripts/fuzz.sh.
#include "core/error.hpp"
#include "io/case/case_file.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const si::Case c = si::io::parse_case(text, "fuzz.toml", SI_RESOURCE_DIR "/cases");
    const std::string written = si::io::case_to_toml(c);
    if (si::io::case_to_toml(si::io::parse_case(written, "fuzz.toml", SI_RESOURCE_DIR "/cases")) !=
        written)
      std::abort(); // the writer and the reader disagree
  } catch (const si::InputError&) {
  }
  return 0;
}
