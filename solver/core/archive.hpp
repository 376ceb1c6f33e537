#pragma once
// How a solver's saved state is listed for a checkpoint file, without the solver doing any I/O:
// each snapshot type has a free function
//
//   template <class Ar, class S> void visit_fields(Ar& ar, S& s)   // S = the snapshot, or const
//
// that names every member to the archive, in a fixed order: ar("time", s.time); ... The same
// function writes (a writing archive, S const) and reads (a reading archive, S non-const), so
// the two cannot drift. io/results/checkpoint.hpp has the file archives; tests use their own.
//
// An archive `Ar` offers operator()(const char* name, T& value) for T:
//   - arithmetic types and enums (bool, int, long long, std::size_t, double, std::uint8_t, ...),
//   - std::vector of those, std::array of those, std::string,
//   - std::vector<std::array<arithmetic, N>>,
// and `Ar::loading` (constexpr bool): true while reading, so that a snapshot can rebuild what
// is derived from the members it read (spans into a block, cached sizes) with
// `if constexpr (Ar::loading) ...`. Names are checked on reading: a file whose field list
// differs from the code's is refused (another version).
#include <concepts>
#include <type_traits>

namespace si {

/// The snapshot types a visit_fields overload may be called for (const or not).
template <class S, class T>
concept SnapshotOf = std::same_as<std::remove_const_t<S>, T>;

} // namespace si
