#include "io/results/history_io.hpp"

#include "core/error.hpp"
#include "io/case/file_util.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <stdexcept>

namespace si::io {

namespace {

std::string header_cell(const HistoryColumn& c) {
  if (c.name.find_first_of(",\"\n\r[") != std::string::npos ||
      c.unit.find_first_of(",\"\n\r[]") != std::string::npos)
    throw std::invalid_argument(fmt::format(
        "history column '{} [{}]': names and units may not contain , \" [ ] or newlines", c.name,
        c.unit));
  return fmt::format("{} [{}]", c.name, c.unit);
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos
                                                                     : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

} // namespace

void write_history_csv(const std::filesystem::path& file, const History& h) {
  std::string out;
  const auto& cols = h.columns();
  for (std::size_t j = 0; j < cols.size(); ++j) {
    if (j) out += ',';
    out += header_cell(cols[j]);
  }
  out += '\n';
  for (std::size_t i = 0; i < h.rows(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j) {
      if (j) out += ',';
      // fmt's "{}" is the shortest representation that parses back to the same double.
      out += fmt::format("{}", cols[j].values[i]);
    }
    out += '\n';
  }
  write_file_atomic(file, out);
}

History read_history_csv(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const FileError& e) {
    throw InputError(file.string(), 0, "", e.what());
  }
  History h;
  std::size_t pos = 0;
  int line_no = 0;
  std::size_t ncols = 0;
  std::vector<double> row;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view line = trim(std::string_view(text).substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    const auto cells = split(line);
    if (ncols == 0) {
      for (const auto cell_raw : cells) {
        const std::string_view cell = trim(cell_raw);
        const std::size_t open = cell.rfind(" [");
        if (open != std::string_view::npos && cell.back() == ']')
          h.add_column(std::string(trim(cell.substr(0, open))),
                       std::string(cell.substr(open + 2, cell.size() - open - 3)));
        else
          h.add_column(std::string(cell), "1");
      }
      ncols = cells.size();
      continue;
    }
    if (cells.size() != ncols)
      throw InputError(
          file.string(), line_no, "",
          fmt::format("row has {} values, the header has {} columns", cells.size(), ncols));
    row.assign(ncols, 0.0);
    for (std::size_t j = 0; j < ncols; ++j) {
      const std::string_view cell = trim(cells[j]);
      const char* first = cell.data();
      const char* last = cell.data() + cell.size();
      if (!cell.empty() && *first == '+') ++first;
      const auto res = std::from_chars(first, last, row[j]);
      if (cell.empty() || res.ec != std::errc() || res.ptr != last)
        throw InputError(file.string(), line_no, h.columns()[j].name,
                         fmt::format("'{}' is not a number; accepted: a decimal floating-point "
                                     "value, inf or nan",
                                     cell));
    }
    h.append(row);
  }
  return h;
}

nlohmann::json summary_to_json(const Summary& s) {
  nlohmann::json root = nlohmann::json::object();
  for (const auto& [key, value] : s.entries) {
    nlohmann::json* node = &root;
    std::size_t start = 0;
    while (true) {
      const std::size_t dot = key.find('.', start);
      const std::string part =
          key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      if (part.empty())
        throw std::invalid_argument(fmt::format("summary key '{}' has an empty part", key));
      if (dot == std::string::npos) {
        if (node->contains(part))
          throw std::invalid_argument(
              fmt::format("summary key '{}' clashes with another key", key));
        nlohmann::json v;
        std::visit(
            [&](const auto& x) {
              using T = std::decay_t<decltype(x)>;
              if constexpr (std::is_same_v<T, double>)
                v = std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
              else
                v = x;
            },
            value);
        (*node)[part] = std::move(v);
        break;
      }
      nlohmann::json& child = (*node)[part];
      if (child.is_null()) child = nlohmann::json::object();
      if (!child.is_object())
        throw std::invalid_argument(
            fmt::format("summary key '{}': '{}' is already a value, not a group", key, part));
      node = &child;
      start = dot + 1;
    }
  }
  return root;
}

void write_summary_json(const std::filesystem::path& file, const Summary& s) {
  write_file_atomic(file, summary_to_json(s).dump(2) + "\n");
}

nlohmann::json read_summary_json(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const FileError& e) {
    throw InputError(file.string(), 0, "", e.what());
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t upto = std::min(text.size(), e.byte);
    const int line = 1 + static_cast<int>(std::count(
                             text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
    throw InputError(file.string(), line, "", fmt::format("JSON syntax error: {}", e.what()));
  }
}

} // namespace si::io
