#pragma once
// Case -> LS-DYNA keyword deck (docs/keyword.md): the target's Gmsh mesh and the Euler grid as
// the driver builds them (driver/model.hpp), materials, supports, springs, symmetry and the
// coupling, in fixed-format cards (SI units), plus the "$SI" cards that make the deck import back
// into the same case.
#include "core/case.hpp"

#include <string>

namespace si::keyword {

/// The deck's text. InputError for a case a deck cannot hold (rigid_plate targets: the wall is
/// the Euler grid's boundary, not a part) and for the driver's own set-up errors.
std::string export_deck(const Case& c);

} // namespace si::keyword
