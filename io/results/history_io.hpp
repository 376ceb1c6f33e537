#pragma once
// Histories as CSV (histories.csv) and the run summary as JSON (summary.json).
#include "core/history.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace si::io {

/// CSV with a header row `name [unit]` per column and one row per record, every value written
/// in the shortest form that reads back bit-identical. Written atomically.
void write_history_csv(const std::filesystem::path& file, const History& h);
/// Reads what write_history_csv wrote (or any CSV with `name [unit]` headers; a header without
/// brackets gets unit "1"). Bad content -> si::InputError with the line.
History read_history_csv(const std::filesystem::path& file);

/// JSON object; dotted keys ("energy.error_rel") become nested objects. Written atomically.
/// Non-finite doubles are written as null (JSON has no NaN). A key that is both a value and a
/// parent ("a" and "a.b") -> std::invalid_argument.
void write_summary_json(const std::filesystem::path& file, const Summary& s);
nlohmann::json summary_to_json(const Summary& s);
/// Parses a JSON file; bad JSON -> si::InputError with the line.
nlohmann::json read_summary_json(const std::filesystem::path& file);

} // namespace si::io
