#include <gtest/gtest.h>

// mdp/scalar.hpp includes Boost's mpfr (and silences GCC 12's false
// -Wrestrict in it, which mpfr_float's str() for the messages would print).
#include "mdp/scalar.hpp"

using olc::parse_rational;
using olc::Rational;

TEST(ParseRational, ReadsFractionsDecimalsAndIntegersExactly) {
  EXPECT_EQ(*parse_rational("1/3"), Rational(1, 3));
  EXPECT_EQ(*parse_rational("-2/6"), Rational(-1, 3));
  EXPECT_EQ(*parse_rational("0.1"), Rational(1, 10));
  EXPECT_EQ(*parse_rational("-.25"), Rational(-1, 4));
  EXPECT_EQ(*parse_rational("1.5e-3"), Rational(3, 2000));
  EXPECT_EQ(*parse_rational("2E2"), Rational(200));
  EXPECT_EQ(*parse_rational("0017"), Rational(17));  // leading zeros are decimal, not octal
  EXPECT_EQ(*parse_rational("010/08"), Rational(5, 4));
  EXPECT_EQ(*parse_rational("42"), Rational(42));
}

TEST(ParseRational, RejectsWhatIsNotAFiniteNumber) {
  for (const char* bad : {"", "inf", "nan", "1/0", "0x10", "1/", "/2", "1.2.3", "e5", "1e", "abc", "1/2/3", "--1"})
    EXPECT_FALSE(parse_rational(bad).has_value()) << bad;
}

TEST(ToText, RationalsPrintAsFractions) {
  EXPECT_EQ(olc::to_text(Rational(6, 4)), "3/2");
  EXPECT_EQ(olc::to_text(Rational(-5)), "-5");
}

TEST(FromRational, MpfrCarriesFiftyDigits) {
  olc::Mpfr::default_precision(50);
  olc::Mpfr third = olc::from_rational<olc::Mpfr>(Rational(1, 3));
  // |1/3 - x| below 10^-49 shows the precision is really ~50 digits.
  olc::Mpfr error = boost::multiprecision::abs(third * 3 - 1);
  EXPECT_LT(error, olc::Mpfr("1e-49"));
  EXPECT_GT(boost::multiprecision::abs(olc::Mpfr(1.0 / 3.0) * 3 - 1), olc::Mpfr("1e-20"));
}
