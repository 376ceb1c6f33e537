#include "io/case/toml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fmt/core.h>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

namespace si::io::detail {

NumberCheck any_number() {
  return {[](double v) { return std::isfinite(v); }, "any finite number"};
}
NumberCheck positive() {
  return {[](double v) { return std::isfinite(v) && v > 0; }, "> 0"};
}
NumberCheck non_negative() {
  return {[](double v) { return std::isfinite(v) && v >= 0; }, ">= 0"};
}
NumberCheck non_positive() {
  return {[](double v) { return std::isfinite(v) && v <= 0; }, "<= 0"};
}
NumberCheck at_least(double lo) {
  return {[lo](double v) { return std::isfinite(v) && v >= lo; }, fmt::format(">= {}", lo)};
}
NumberCheck range(double lo, double hi, bool lo_open, bool hi_open) {
  std::string text = fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  return {[=](double v) {
            if (!std::isfinite(v)) return false;
            const bool lo_ok = lo_open ? v > lo : v >= lo;
            const bool hi_ok = hi_open ? v < hi : v <= hi;
            return lo_ok && hi_ok;
          },
          text};
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub =
          prev[j - 1] + (std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                                 std::tolower(static_cast<unsigned char>(b[j - 1]))
                             ? 0
                             : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(std::string_view key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // A prefix match ("velocity" for "velocity_m_s") counts as close whatever the distance.
  for (const auto& c : candidates)
    if (!key.empty() && c.rfind(key, 0) == 0) return c;
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  return best_d <= limit ? best : std::string{};
}

std::string join_alternatives(const std::vector<std::string>& names, std::string_view last_sep) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += (i + 1 == names.size()) ? std::string(last_sep) : std::string(", ");
    s += names[i];
  }
  return s;
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\r':
      out += "\\r";
      break;
    default:
      if (c < 0x20 || c == 0x7f)
        out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
      else
        out += ch;
    }
  }
  return out + "\"";
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Shortest text that reads back bit-identical: fmt's "{}" (1500, 0.0014) or, when shorter, the
  // shortest %g form (4.502e+10 rather than 45020000000).
  std::string s = fmt::format("{}", v);
  for (int p = 1; p <= 17; ++p) {
    const std::string g = fmt::format("{:.{}g}", v, p);
    if (std::strtod(g.c_str(), nullptr) == v) {
      const auto cost = [](const std::string& t) {
        return t.size() + (t.find_first_of(".eEn") == std::string::npos ? 2 : 0); // + ".0"
      };
      if (cost(g) < cost(s)) s = g;
      break;
    }
  }
  if (s.find_first_of(".eE") == std::string::npos) s += ".0"; // stays a TOML float
  return s;
}

std::string type_name(const toml::node& node) {
  static constexpr std::pair<toml::node_type, const char*> kNames[] = {
      {toml::node_type::table, "table"},
      {toml::node_type::array, "array"},
      {toml::node_type::string, "string"},
      {toml::node_type::integer, "integer"},
      {toml::node_type::floating_point, "float"},
      {toml::node_type::boolean, "boolean"},
      {toml::node_type::date, "date"},
      {toml::node_type::time, "time"},
      {toml::node_type::date_time, "date-time"}};
  for (const auto& [type, name] : kNames)
    if (node.type() == type) return name;
  return "nothing";
}

std::string describe_value(const toml::node& node) {
  if (const auto* s = node.as_string()) return quote(s->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return format_double(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return "a table";
  std::ostringstream os;
  if (const auto* a = node.as_array())
    os << *a;
  else if (const auto* d = node.as_date())
    os << *d;
  else if (const auto* t = node.as_time())
    os << *t;
  else if (const auto* dt = node.as_date_time())
    os << *dt;
  std::string s = os.str();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

int line_of(const toml::node* node) {
  return node ? static_cast<int>(node->source().begin.line) : 0;
}

TableReader::TableReader(const toml::table& table, std::string file, std::string prefix)
    : table_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string TableReader::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TableReader::fail(std::string_view key, const toml::node* node,
                       const std::string& message) const {
  throw InputError(file_, line_of(node), full_key(key), message);
}

void TableReader::require(std::string_view key, std::string_view accepted) const {
  if (has(key)) return;
  const int line = std::max(1, static_cast<int>(table_.source().begin.line));
  throw InputError(file_, line, full_key(key),
                   fmt::format("required key missing in {}; accepted: {}",
                               prefix_.empty() ? std::string("the file") : "[" + prefix_ + "]",
                               accepted));
}

const toml::node* TableReader::get(std::string_view key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  return table_.get(key);
}

double TableReader::number(std::string_view key, const toml::node& node, const NumberCheck& check,
                           bool integer_only) const {
  double v = 0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point(); f && !integer_only) {
    v = f->get();
  } else {
    fail(key, &node,
         fmt::format("expected {}, got {} {}", integer_only ? "an integer" : "a number",
                     type_name(node), describe_value(node)));
  }
  if (!check.ok(v))
    fail(key, &node,
         fmt::format("value {} is out of range; accepted: {}", describe_value(node),
                     check.accepted));
  return v;
}

bool TableReader::read(std::string_view key, double& out, const NumberCheck& check) {
  const toml::node* n = get(key);
  if (!n) return false;
  out = number(key, *n, check, false);
  return true;
}

bool TableReader::read(std::string_view key, long long& out, const NumberCheck& check) {
  const toml::node* n = get(key);
  if (!n) return false;
  number(key, *n, check, true);
  out = n->as_integer()->get();
  return true;
}

bool TableReader::read(std::string_view key, int& out, const NumberCheck& check) {
  long long v = 0;
  if (!read(key, v, check)) return false;
  if (v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min())
    fail(key, table_.get(key), fmt::format("value {} does not fit a 32-bit integer", v));
  out = static_cast<int>(v);
  return true;
}

bool TableReader::read(std::string_view key, bool& out) {
  const toml::node* n = get(key);
  if (!n) return false;
  const auto* b = n->as_boolean();
  if (!b)
    fail(key, n,
         fmt::format("expected a boolean (true or false), got {} {}", type_name(*n),
                     describe_value(*n)));
  out = b->get();
  return true;
}

bool TableReader::read(std::string_view key, std::string& out,
                       const std::vector<std::string>& allowed, bool allow_empty) {
  const toml::node* n = get(key);
  if (!n) return false;
  const auto* s = n->as_string();
  if (!s) {
    std::vector<std::string> quoted;
    for (const auto& a : allowed) quoted.push_back(quote(a));
    const std::string what =
        allowed.empty() ? "a string" : "a string, one of " + join_alternatives(quoted, " or ");
    fail(key, n, fmt::format("expected {}, got {} {}", what, type_name(*n), describe_value(*n)));
  }
  const std::string& v = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::vector<std::string> quoted;
    for (const auto& a : allowed) quoted.push_back(quote(a));
    const std::string near = nearest(v, allowed);
    fail(key, n,
         fmt::format("unknown value {}; accepted: {}{}", quote(v),
                     join_alternatives(quoted, " or "),
                     near.empty() ? "" : fmt::format(" (did you mean {}?)", quote(near))));
  }
  if (v.empty() && !allow_empty) fail(key, n, "empty string; accepted: a non-empty string");
  out = v;
  return true;
}

const toml::array* TableReader::array_at(std::string_view key, std::string_view expected) {
  const toml::node* n = get(key);
  if (!n) return nullptr;
  const auto* a = n->as_array();
  if (!a)
    fail(key, n,
         fmt::format("expected {}, got {} {}", expected, type_name(*n), describe_value(*n)));
  return a;
}

bool TableReader::read(std::string_view key, std::vector<double>& out, const NumberCheck& check) {
  const toml::array* a = array_at(key, "an array of numbers");
  if (!a) return false;
  std::vector<double> v;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    v.push_back(number(fmt::format("{}[{}]", key, i), e, check, false));
  }
  out = std::move(v);
  return true;
}

bool TableReader::read(std::string_view key, std::vector<std::string>& out) {
  const toml::array* a = array_at(key, "an array of strings");
  if (!a) return false;
  std::vector<std::string> v;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const auto* s = e.as_string();
    if (!s || s->get().empty())
      fail(fmt::format("{}[{}]", key, i), &e,
           fmt::format("expected a non-empty string, got {} {}", type_name(e), describe_value(e)));
    v.push_back(s->get());
  }
  out = std::move(v);
  return true;
}

bool TableReader::read_fixed(std::string_view key, std::vector<double>& out, std::size_t n_expected,
                             const NumberCheck& check, bool integers) {
  const char* what = integers ? "integers" : "numbers";
  const toml::array* a = array_at(key, fmt::format("an array of {} {}", n_expected, what));
  if (!a) return false;
  if (a->size() != n_expected)
    fail(key, a,
         fmt::format("expected an array of {} {}, got {} element(s): {}", n_expected, what,
                     a->size(), describe_value(*a)));
  out.clear();
  for (std::size_t i = 0; i < a->size(); ++i)
    out.push_back(number(fmt::format("{}[{}]", key, i), *a->get(i), check, integers));
  return true;
}

const toml::table* TableReader::table(std::string_view key) {
  const toml::node* n = get(key);
  if (!n) return nullptr;
  const auto* t = n->as_table();
  if (!t)
    fail(key, n,
         fmt::format("expected a table ([{}]), got {} {}", full_key(key), type_name(*n),
                     describe_value(*n)));
  return t;
}

void TableReader::finish() const {
  for (const auto& [k, node] : table_) {
    const std::string_view key = k.str();
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    const std::string near = nearest(key, known_);
    std::vector<std::string> accepted = known_;
    std::sort(accepted.begin(), accepted.end());
    const std::string where = prefix_.empty() ? "at the top level" : "in [" + prefix_ + "]";
    throw InputError(file_, static_cast<int>(k.source().begin.line), full_key(key),
                     fmt::format("unknown key {}{}; accepted: {}", where,
                                 near.empty() ? "" : fmt::format(" (did you mean '{}'?)", near),
                                 join_alternatives(accepted, ", ")));
  }
}

toml::table parse_toml(std::string_view text, const std::string& file_for_messages) {
  try {
    return toml::parse(text, file_for_messages);
  } catch (const toml::parse_error& e) {
    throw InputError(file_for_messages, static_cast<int>(e.source().begin.line), "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

std::string read_text_file(const std::string& path, std::string_view what,
                           const std::string& ref_file, int ref_line, const std::string& ref_key) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const std::string why = std::strerror(errno);
    if (ref_file.empty())
      throw InputError(path, 0, "", fmt::format("cannot open {} ({})", what, why));
    throw InputError(ref_file, ref_line, ref_key,
                     fmt::format("cannot open {} '{}' ({})", what, path, why));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

} // namespace si::io::detail
