#pragma once
// Time histories: named columns with units, one row per recorded cycle. Writers turn it into CSV.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace si {

struct HistoryColumn {
  std::string name; ///< e.g. "wall_force"
  std::string unit; ///< e.g. "N"; "1" for nondimensional
  std::vector<double> values;
};

class History {
public:
  /// Adds a column and returns its index. All columns must be added before the first row.
  std::size_t add_column(std::string name, std::string unit) {
    if (rows_ > 0) throw std::logic_error("History: column added after rows");
    columns_.push_back({std::move(name), std::move(unit), {}});
    return columns_.size() - 1;
  }
  /// Appends one row; `row.size()` must equal the number of columns.
  void append(const std::vector<double>& row) {
    if (row.size() != columns_.size()) throw std::logic_error("History: row size mismatch");
    for (std::size_t i = 0; i < row.size(); ++i) columns_[i].values.push_back(row[i]);
    ++rows_;
  }
  /// A history with these columns (all of one length): a restarted run's (checkpoints).
  static History from_columns(std::vector<HistoryColumn> columns) {
    History h;
    h.rows_ = columns.empty() ? 0 : columns.front().values.size();
    for (const auto& c : columns)
      if (c.values.size() != h.rows_) throw std::logic_error("History: columns of unequal length");
    h.columns_ = std::move(columns);
    return h;
  }
  std::size_t rows() const { return rows_; }
  const std::vector<HistoryColumn>& columns() const { return columns_; }
  const HistoryColumn* find(const std::string& name) const {
    for (const auto& c : columns_)
      if (c.name == name) return &c;
    return nullptr;
  }

private:
  std::vector<HistoryColumn> columns_;
  std::size_t rows_ = 0;
};

/// summary.json content: ordered key/value pairs (keys may be dotted: "energy.error_rel").
using SummaryValue = std::variant<bool, long long, double, std::string>;
struct Summary {
  std::vector<std::pair<std::string, SummaryValue>> entries;
  void set(const std::string& key, SummaryValue v) {
    for (auto& e : entries)
      if (e.first == key) {
        e.second = std::move(v);
        return;
      }
    entries.emplace_back(key, std::move(v));
  }
};

} // namespace si
