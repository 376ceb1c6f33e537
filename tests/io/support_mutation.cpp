#include "support_mutation.hpp"

#include "io/case/file_util.hpp"

#include <algorithm>
#include <sstream>

namespace si::test {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

} // namespace

std::string mutate_case_text(const std::string& text, std::mt19937_64& rng) {
  static const std::vector<std::string> values = {
      "0",          "-1",       "1e300",      "-1e-300", "nan", "inf",   "\"\"",
      "\"x\"",      "true",     "[]",         "[1, 2]",  "{}",  "1e-30", "2147483648",
      "0.5",        "\"none\"", "[[1]]",      "-0.0",    "7",   "1e9",   "\"../../etc/passwd\"",
      "[\"a\", 1]", "=",        "\"\\u0000\""};
  auto lines = lines_of(text);
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < edits && !lines.empty(); ++k) {
    const std::size_t i = rng() % lines.size();
    std::string& l = lines[i];
    switch (rng() % 6) {
    case 0:
    case 1:
    case 2: { // a value replaced
      const auto eq = l.find('=');
      if (eq != std::string::npos) l = l.substr(0, eq + 1) + " " + values[rng() % values.size()];
      break;
    }
    case 3:
      lines.erase(lines.begin() + static_cast<long>(i));
      break;
    case 4:
      lines.insert(lines.begin() + static_cast<long>(i), l);
      break; // a key twice
    default:
      l = l.substr(0, rng() % (l.size() + 1));
      break; // cut
    }
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

std::vector<std::pair<std::string, std::string>> read_case_files(const std::filesystem::path& dir,
                                                                 bool (*keep)(const std::string&)) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (keep && !keep(name)) continue;
    files.emplace_back(name, io::read_file(e.path()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

} // namespace si::test
