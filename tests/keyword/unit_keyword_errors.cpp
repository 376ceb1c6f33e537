// Bad decks: each error names the file, the line and the field; ignored keywords are reported
// with their lines; a card edited after the export wins over the $SI card and says so.
#include "core/error.hpp"
#include "keyword/cards.hpp"
#include "keyword/export.hpp"
#include "keyword/import.hpp"
#include "support_keyword.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

namespace si::keyword {
namespace {

using test::line_of;
using test::line_text;
using test::replace_once;

const std::string& deck() {
  static const std::string d = export_deck(test::shipped_case("plate_154_coarse"));
  return d;
}

/// The InputError of importing `text` (a test failure when there is none).
InputError import_error(const std::string& text) {
  try {
    import_deck(text, "bad.k", ".");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", 0, "", "");
}

TEST(KeywordErrors, AMalformedFieldNamesFileLineAndField) {
  // The gelatin's density: the second field of the card after the title.
  const int title = line_of(deck(), "*MAT_NULL_TITLE");
  const int card = title + 3; // title card, comment, the card
  const std::string text = line_text(deck(), card);
  ASSERT_EQ(text.substr(10, 10), "      960.");
  const std::string bad =
      replace_once(deck(), text, text.substr(0, 10) + "      9x0." + text.substr(20));
  const InputError e = import_error(bad);
  EXPECT_EQ(e.file(), "bad.k");
  EXPECT_EQ(e.line(), card);
  EXPECT_EQ(e.key(), "*MAT_NULL_TITLE RO");
  EXPECT_NE(std::string(e.what()).find("'9x0.' (columns 11-20) is not a number"), std::string::npos)
      << e.what();
}

TEST(KeywordErrors, AValueOutOfRangeNamesTheCardItCameFrom) {
  // VZ = +154: the projectile would fly away from the target (speed -154 m/s).
  const int kw = line_of(deck(), "*INITIAL_VOLUME_FRACTION_GEOMETRY");
  const std::string card = line_text(deck(), kw + 4);
  ASSERT_NE(card.find("     -154."), std::string::npos) << card;
  const InputError e = import_error(replace_once(deck(), "     -154.", "      154."));
  EXPECT_EQ(e.line(), kw + 4);
  EXPECT_EQ(e.key(), "*INITIAL_VOLUME_FRACTION_GEOMETRY VZ (projectile.velocity_m_s)");
}

TEST(KeywordErrors, TabsLongLinesAndAMissingKeywordLineAreRefused) {
  const int node = line_of(deck(), "*NODE") + 2;
  const std::string n = line_text(deck(), node);
  EXPECT_EQ(import_error(replace_once(deck(), n, n.substr(0, 8) + "\t" + n.substr(9))).line(),
            node);
  EXPECT_EQ(import_error(replace_once(deck(), n, n + std::string(81 - n.size(), '0'))).line(),
            node);
  EXPECT_EQ(import_error(replace_once(deck(), "*KEYWORD\n", "*NODE\n")).line(), 1);
  EXPECT_EQ(import_error(replace_once(deck(), "*KEYWORD\n", "1 2 3\n*KEYWORD\n")).line(), 1);
}

TEST(KeywordErrors, MissingPartsOfTheModelAreNamed) {
  // A cone instead of a cylinder.
  const int kw = line_of(deck(), "*INITIAL_VOLUME_FRACTION_GEOMETRY");
  const std::string geo = line_text(deck(), kw + 6);
  const std::string cone = geo.substr(0, 70) + "     0.036";
  const InputError e = import_error(replace_once(deck(), geo, cone));
  EXPECT_EQ(e.line(), kw + 6);
  EXPECT_EQ(e.key(), "*INITIAL_VOLUME_FRACTION_GEOMETRY R2");
  // No support at all: the clamped edge's constraint removed.
  const std::string spc = "*BOUNDARY_SPC_SET\n$     NSID       CID      DOFX      DOFY      DOFZ"
                          "     DOFRX     DOFRY     DOFRZ\n         1         0         1"
                          "         1         1         1         1         1\n";
  EXPECT_NE(std::string(import_error(replace_once(deck(), spc, "")).what()).find("no support"),
            std::string::npos);
}

TEST(KeywordErrors, IgnoredKeywordsAreReportedWithTheirLines) {
  const std::string extra = "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n         1         2\n"
                            "*HOURGLASS\n         1         4\n";
  const std::string text = replace_once(deck(), "*END\n", extra + "*END\n");
  const ImportResult r = import_deck(text, "extra.k", ".");
  const int contact = line_of(text, "*CONTACT_AUTOMATIC");
  ASSERT_EQ(r.ignored.size(), 2u);
  EXPECT_EQ(
      r.ignored[0].rfind(fmt::format("line {}: *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE", contact), 0),
      0u)
      << r.ignored[0];
  EXPECT_EQ(r.ignored[1].rfind(fmt::format("line {}: *HOURGLASS", contact + 2), 0), 0u)
      << r.ignored[1];
}

TEST(KeywordErrors, ACardEditedAfterTheExportWinsOverTheSiCard) {
  // C1 of the EOS is held exactly in a $SI card; a new value on the card is taken, with a note.
  const int kw = line_of(deck(), "*EOS_LINEAR_POLYNOMIAL");
  const std::string card = line_text(deck(), kw + 2);
  ASSERT_EQ(card.substr(20, 10), " 3.71246e8") << card;
  const std::string edited = card.substr(0, 20) + "     3.8e8" + card.substr(30);
  const ImportResult r = import_deck(replace_once(deck(), card, edited), "edited.k", ".");
  EXPECT_EQ(r.c.projectile.resolved.eos.polynomial.c[1], 3.8e8);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("*EOS_LINEAR_POLYNOMIAL C1"), std::string::npos) << r.notes[0];
}

TEST(KeywordCards, RealFieldsAreExactWhenTheyFitAndClosestWhenNot) {
  bool exact = false;
  EXPECT_EQ(real_field(4.502e10, 9, &exact), "4.502e10");
  EXPECT_TRUE(exact);
  EXPECT_EQ(real_field(154.0, 9, &exact), "154.");
  EXPECT_EQ(real_field(5e-5, 9, &exact), "5e-5");
  EXPECT_EQ(real_field(-0.3048, 15, &exact), "-0.3048");
  EXPECT_EQ(real_field(371245691.3308536, 9, &exact), "3.71246e8"); // 10 digits do not fit
  EXPECT_FALSE(exact);
  EXPECT_EQ(real_field(1.0 / 3.0, 9, &exact), "0.3333333");
  EXPECT_FALSE(exact);
}

TEST(KeywordCards, FreeFormatCardsAndFortranExponentsAreRead) {
  const Deck d = split_deck("*KEYWORD\n*MAT_NULL\n2, 960.0, -1.5D+3\n         1  1.5d2\n", "f.k");
  ASSERT_EQ(d.keywords.size(), 2u);
  const Keyword& k = d.keywords[1];
  const FieldReader f(d, k, k.cards[0]);
  EXPECT_EQ(f.i(0, "MID"), 2);
  EXPECT_EQ(f.r(1, "RO"), 960.0);
  EXPECT_EQ(f.r(2, "PC"), -1500.0);
  EXPECT_EQ(FieldReader(d, k, k.cards[1]).r(1, "RO"), 150.0);
}

} // namespace
} // namespace si::keyword
