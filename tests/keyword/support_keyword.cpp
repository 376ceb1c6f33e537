#include "support_keyword.hpp"

#include "io/case/case_file.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace si::keyword::test {

Case shipped_case(const std::string& name) {
  Case c = io::load_case(std::string(SI_RESOURCE_DIR) + "/cases/" + name + ".toml");
  c.source_file.clear();
  return c;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  EXPECT_NE(p, std::string::npos) << "'" << from << "' not in the text";
  if (p != std::string::npos) text.replace(p, from.size(), to);
  return text;
}

int line_of(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.rfind(prefix, 0) == 0) return n;
  return 0;
}

std::string line_text(const std::string& text, int line) {
  std::istringstream in(text);
  std::string s;
  for (int n = 1; std::getline(in, s); ++n)
    if (n == line) return s;
  return {};
}

} // namespace si::keyword::test
