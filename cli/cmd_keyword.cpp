// softimpact export-keyword CASE.toml -o model.k / import-keyword model.k -o case.toml: LS-DYNA
// keyword decks both ways (keyword/, docs/keyword.md).
#include "commands.hpp"
#include "io/case/case_file.hpp"
#include "io/case/file_util.hpp"
#include "keyword/export.hpp"
#include "keyword/import.hpp"

#include <fmt/core.h>
#include <memory>

namespace si::cli {

void add_keyword_commands(CLI::App& app) {
  struct Paths {
    std::string in, out;
  };
  auto ex = std::make_shared<Paths>();
  auto* e = app.add_subcommand(
      "export-keyword", "Write a case as an LS-DYNA keyword deck (SI units; docs/keyword.md)");
  e->add_option("case", ex->in, "case file (TOML)")->required();
  e->add_option("-o,--output", ex->out, "keyword deck to write (.k)")->required();
  e->callback([ex] {
    const Case c = io::load_case(ex->in);
    const std::string deck = keyword::export_deck(c);
    io::write_file_atomic(ex->out, deck);
    fmt::print("case {} -> {} ({} lines)\n", c.name, ex->out,
               std::count(deck.begin(), deck.end(), '\n'));
  });

  auto im = std::make_shared<Paths>();
  auto* i = app.add_subcommand("import-keyword",
                               "Read an LS-DYNA keyword deck into a case file (the subset "
                               "SoftImpact models; docs/keyword.md)");
  i->add_option("deck", im->in, "keyword deck (.k)")->required();
  i->add_option("-o,--output", im->out, "case file to write (TOML)")->required();
  i->callback([im] {
    const keyword::ImportResult r = keyword::import_deck_file(im->in);
    for (const auto& s : r.ignored) fmt::print("ignored: {}\n", s);
    for (const auto& s : r.notes) fmt::print("note: {}\n", s);
    io::write_file_atomic(im->out, io::case_to_toml(r.c));
    fmt::print("{} -> {} (case {}; {} keyword(s) ignored)\n", im->in, im->out, r.c.name,
               r.ignored.size());
  });
}

} // namespace si::cli
