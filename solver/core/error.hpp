#pragma once
// Errors that cross module boundaries. Input errors name the file, line, key and what is accepted,
// so the CLI can print one line and exit with code 2; solver errors name cell/element, time, cause.
#include <stdexcept>
#include <string>
#include <string_view>

namespace si {

/// Bad user input (case or material file, command line). `what()` is the full one-line message.
class InputError : public std::runtime_error {
public:
  InputError(std::string file, int line, std::string key, std::string message)
      : std::runtime_error(format(file, line, key, message)), file_(std::move(file)), line_(line),
        key_(std::move(key)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

private:
  // append() rather than operator+: GCC 12 reports a false -Wrestrict on chained string '+'.
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    std::string s;
    s.append(file.empty() ? std::string_view("<input>") : std::string_view(file));
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append("'").append(key).append("': ");
    s.append(message);
    return s;
  }
  std::string file_;
  int line_;
  std::string key_;
};

/// The solver cannot continue (NaN, negative density or volume, collapsed time step).
class SolverError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace si
