#pragma once
// The "$SI" comment cards of an exported deck: the case keys that no LS-DYNA card carries (or
// carries only rounded to its columns), as TOML dotted keys, so that importing the deck gives
// back the case exactly (docs/keyword.md, "The $SI block"). LS-DYNA reads them as comments.
#include "core/case.hpp"
#include "keyword/cards.hpp"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace si::keyword {

/// Every key of the resolved case (io::case_to_toml), dotted ("target.resolved.xt"), with its
/// TOML value text, in the file's order.
std::vector<std::pair<std::string, std::string>> case_entries(const Case& c);

/// The "$SI key = value" cards of the entries not in `carded` (longer ones continue on "$SI+"
/// cards), each at most 80 columns.
std::string block_cards(const std::vector<std::pair<std::string, std::string>>& entries,
                        const std::set<std::string>& carded);

/// One block entry as read back: its TOML value text and the deck line of its card.
struct BlockEntry {
  std::string value;
  int line = 0;
};
/// The entries of a deck's $SI cards. InputError (file, line) for a card without "key = value".
std::map<std::string, BlockEntry> read_block(const Deck& deck);

} // namespace si::keyword
