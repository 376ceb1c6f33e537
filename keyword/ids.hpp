#pragma once
// The ids an exported deck uses (docs/keyword.md, "Layout"); the importer looks for the same
// roles by content, not by these numbers, so decks renumbered by another tool still import.
namespace si::keyword::ids {
inline constexpr int kTargetPart = 1, kGelatinPart = 2, kVoidPart = 3, kFirstSpringPart = 10;
inline constexpr int kShellSection = 1, kSolidSection = 2, kSpringSection = 3;
inline constexpr int kFabricMat = 1, kGelatinMat = 2, kVoidMat = 3, kFirstSpringMat = 10;
inline constexpr int kGelatinEos = 1;
inline constexpr int kEdgeSet = 1, kSymXSet = 2, kSymYSet = 3, kAleSymXSet = 4, kAleSymYSet = 5,
                     kAleWallSet = 6;
inline constexpr int kCoupling = 1, kFirstOrientation = 1;
/// The gelatin and the void are multi-material groups 1 and 2 (the order of their cards).
inline constexpr int kGelatinGroup = 1, kVoidGroup = 2;
} // namespace si::keyword::ids
