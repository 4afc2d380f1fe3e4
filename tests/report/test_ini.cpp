// Case files read the way the tools' --config reads them (CLI11 INI rules).
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "report/ini.hpp"

using namespace cdem;
using namespace cdem::report;

TEST(Ini, KeysValuesAndComments) {
  const Ini i = Ini::parse(
      "; a comment\n# another\n[section]\ntarget = cube\nvelocity = 1080              ; m/s along -z\n"
      "label = \"plain concrete, 1080 m/s\"\n  fine-size=0.008\nrigid-projectile\n"
      "text = three cracks, at 0 and 90 deg (Fig. 10)\n",
      "case.ini");
  EXPECT_EQ(i.text("target"), "cube");
  EXPECT_DOUBLE_EQ(i.number("velocity"), 1080);
  EXPECT_EQ(i.text("label"), "plain concrete, 1080 m/s");
  EXPECT_DOUBLE_EQ(i.number("fine-size"), 0.008);
  EXPECT_EQ(i.text("text"), "three cracks, at 0 and 90 deg (Fig. 10)");  // commas kept
  EXPECT_FALSE(i.has("rigid-projectile"));  // a bare flag line has no value to report
  EXPECT_FALSE(i.has("a comment"));
}

TEST(Ini, MissingOrBadValuesNameTheFileAndKey) {
  const Ini i = Ini::parse("velocity = fast\n", "cases/x/case.ini");
  try {
    i.number("velocity");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cases/x/case.ini"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos);
  }
  EXPECT_THROW(i.text("target"), InputError);
  EXPECT_FALSE(i.maybe_number("target").has_value());
  EXPECT_THROW(i.maybe_number("velocity"), InputError);
  EXPECT_THROW(Ini::read("/nonexistent/case.ini"), InputError);
}

TEST(Ini, SeedListsAndFlags) {
  const Ini i = Ini::parse("ensemble-seeds = 1 2 3 10 ; ten\nrigid = true\nsoft = off\nbad = maybe\n", "x");
  EXPECT_EQ(i.integers("ensemble-seeds"), (std::vector<long>{1, 2, 3, 10}));
  EXPECT_TRUE(i.integers("absent").empty());
  EXPECT_TRUE(i.flag("rigid", false));
  EXPECT_FALSE(i.flag("soft", true));
  EXPECT_TRUE(i.flag("absent", true));
  EXPECT_THROW(i.flag("bad", true), InputError);
  EXPECT_THROW(Ini::parse("s = 1 x\n", "x").integers("s"), InputError);
}
