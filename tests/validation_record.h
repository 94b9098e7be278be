// Records a test's comparison with a closed form or a bound as a property of
// the running test, so that the test binaries run with
// --gtest_output=xml:FILE give scripts/validation_report.py the tables of
// docs/validation.md: the numbers the tests assert, not a copy of them.
// Recording changes no assertion; call it beside the EXPECT it reports.
//
// A property is "validation_<n>" = "quantity|reference|measured|tolerance|unit":
// - RecordRelativeError: measured / exact - 1 (signed) against a relative
//   tolerance; unit "relative";
// - RecordAbsoluteError: measured - exact (signed) against a tolerance in unit;
// - RecordBound: a measured value (a stretch, a noise, a speed, an angle)
//   against the test's upper bound, in unit ("bound:<unit>").
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace tethersim::testing {

inline std::string ValidationNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

inline void RecordValidation(const std::string& quantity, const std::string& reference, double measured,
                             double tolerance, const std::string& unit) {
  static int count = 0;
  ::testing::Test::RecordProperty(
      "validation_" + std::to_string(++count),
      quantity + "|" + reference + "|" + ValidationNumber(measured) + "|" + ValidationNumber(tolerance) + "|" + unit);
}

// measured against exact (in unit), within tolerance x |exact|.
inline void RecordRelativeError(const std::string& quantity, const std::string& reference, double measured,
                                double exact, double tolerance, const std::string& unit) {
  RecordValidation(quantity, reference + " = " + ValidationNumber(exact) + " " + unit, measured / exact - 1.0,
                   tolerance, "relative");
}

// measured against exact, within tolerance (in unit).
inline void RecordAbsoluteError(const std::string& quantity, const std::string& reference, double measured,
                                double exact, double tolerance, const std::string& unit) {
  RecordValidation(quantity, reference + " = " + ValidationNumber(exact) + " " + unit, measured - exact, tolerance,
                   unit);
}

// measured below bound (in unit).
inline void RecordBound(const std::string& quantity, const std::string& reference, double measured, double bound,
                        const std::string& unit) {
  RecordValidation(quantity, reference, measured, bound, "bound:" + unit);
}

}  // namespace tethersim::testing
