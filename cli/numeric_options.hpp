// cli/numeric_options.hpp — the validators of every numeric command-line option, and the limits
// they share with the budgets file of the gate.
//
// Why not CLI11's own: CLI11 2.1 reads "-1" into an unsigned option as 2^64 - 1 without a word,
// and its PositiveNumber / NonNegativeNumber ranges print their upper limit, DBL_MAX, in full
// ("Value 0 not in range 0.000000 to 1797693...", 309 digits). Here a whole number is digits
// only (no sign, no exponent, no fraction), checked against a range that the message states in
// a form a person reads; a real number must be finite and at least a stated minimum.
#pragma once

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace orientcheck::cli {

/// The most rounding samples one run may ask for, per method and precision (`accuracy
/// --samples`, the gate's `[accuracy] samples` and `--samples`). A sample costs at most ~1.7 µs
/// of one core (the committed study, reports/accuracy.json: 1.0e8 rounding samples of 201
/// methods and precisions, with its other studies, in 165 s of CPU on 2 cores); 10^10 samples
/// are then ~5 hours per method and precision on one core — the largest run anyone can mean,
/// where 10^20 (accepted before) would have run for five million years.
inline constexpr std::uint64_t max_samples = 10'000'000'000ULL;

/// n as a person reads it: "10000000000" is "10^10", 2^64 - 1 is "2^64 - 1".
inline std::string readable_count(std::uint64_t n) {
  if (n == UINT64_MAX) return "2^64 - 1";
  int zeros = 0;
  std::uint64_t m = n;
  while (m >= 10 && m % 10 == 0) {
    m /= 10;
    ++zeros;
  }
  if (m == 1 && zeros >= 6) return fmt::format("10^{}", zeros);
  return std::to_string(n);
}

/// Parse `s` as a whole number in [lo, hi]; "" when it is one, else why not (for messages).
inline std::string whole_number_error(const std::string& s, std::uint64_t lo, std::uint64_t hi) {
  const std::string range = fmt::format("a whole number from {} to {}", readable_count(lo), readable_count(hi));
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return "'" + s + "' is not " + range;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v < lo || v > hi) return s + " is not " + range;
  return "";
}

/// A CLI11 validator: digits only, a value in [lo, hi] (its help text says so).
inline CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator([lo, hi](std::string& s) { return whole_number_error(s, lo, hi); },
                        fmt::format("INT in {}..{}", readable_count(lo), readable_count(hi)));
}

/// A CLI11 validator: a finite real number >= lo (no NaN, no inf).
inline CLI::Validator finite_at_least(double lo) {
  return CLI::Validator(
      [lo](std::string& s) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(s, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != s.size() || !std::isfinite(v) || !(v >= lo))
          return fmt::format("'{}' is not a finite number >= {:g}", s, lo);
        return "";
      },
      fmt::format("NUMBER >= {:g}", lo));
}

}  // namespace orientcheck::cli
