// orientcheck/accuracy/stats.hpp — error statistics that merge exactly.
//
// A Statistic collects one metric over many samples: count, NaN count, maximum (with the input
// that produced it), sum and sum of squares (for mean and RMS), and a histogram. Every part is
// exact and order-independent, so that a run split over threads, or over shards on many machines,
// merges into byte-identical results:
//   * sums are kept in an ExactSum, a fixed-point integer wide enough for every finite double
//     (2^-1126 .. 2^1024): adding a double is exact, so the sum does not depend on the order;
//   * the histogram has fixed bins (20 per decade from 1e-40 to 1e+4, plus zero, overflow and
//     NaN bins): counts add;
//   * the maximum is a max; ties between equal maxima keep the smaller sample index, so the
//     worst input is the same whoever saw it first.
// Percentiles are read from the histogram: the upper edge of the bin that holds the requested
// rank, i.e. an upper bound within a factor 10^(1/20) = 1.122 of the true percentile.
#pragma once

#include <boost/multiprecision/cpp_int.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

namespace orientcheck::accuracy {

/// An exact sum of non-negative finite doubles.
class ExactSum {
 public:
  void add(double v) {
    if (!(v > 0) || !std::isfinite(v)) return;  // zeros add nothing; NaN/Inf are counted elsewhere
    int e = 0;
    const double m = std::frexp(v, &e);  // v = m 2^e, m in [0.5, 1)
    // m·2^53 is an integer (53-bit significand); v = (m 2^53) 2^(e - 53). Shift so the smallest
    // subnormal, 2^-1074, lands at bit 0 + offset: position e - 53 + offset >= 0 for e >= -1073.
    const auto mant = static_cast<std::uint64_t>(std::ldexp(m, 53));
    boost::multiprecision::cpp_int term = mant;
    term <<= static_cast<unsigned>(e - 53 + offset);
    sum_ += term;
  }
  void merge(const ExactSum& o) { sum_ += o.sum_; }
  /// The sum rounded to double (ties and the last bit as boost's conversion does; deterministic).
  double value() const {
    if (sum_ == 0) return 0;
    // Take the top 64 bits and scale: exact to the double's 53 bits (the rest is below them).
    const unsigned bits = static_cast<unsigned>(boost::multiprecision::msb(sum_)) + 1;
    const unsigned drop = bits > 64 ? bits - 64 : 0;
    const boost::multiprecision::cpp_int top = sum_ >> drop;
    const auto top64 = static_cast<std::uint64_t>(top);
    return std::ldexp(static_cast<double>(top64), static_cast<int>(drop) - offset);
  }
  /// Exact serialization (hex of the fixed-point integer), for shard files.
  std::string to_hex() const {
    std::ostringstream s;
    s << std::hex << sum_;
    return s.str();
  }
  static ExactSum from_hex(const std::string& h) {
    ExactSum x;
    x.sum_ = boost::multiprecision::cpp_int("0x" + (h.empty() ? std::string("0") : h));
    return x;
  }
  friend bool operator==(const ExactSum& a, const ExactSum& b) { return a.sum_ == b.sum_; }

 private:
  static constexpr int offset = 1126;  // 2^-1126 = bit 0: covers subnormals with margin
  boost::multiprecision::cpp_int sum_ = 0;
};

/// Fixed logarithmic bins: bin 0 holds exact zeros, bins 1..n values in
/// [10^(lo + (i-1)/per), 10^(lo + i/per)), then one overflow bin; values below 10^lo go to bin 1.
struct Histogram {
  static constexpr int per_decade = 20;
  static constexpr int lowest_decade = -40;  // 1e-40: below any error a double method can show but subnormals
  static constexpr int highest_decade = 4;   // 1e4: above every bounded metric (angles <= pi, ulps up to 1e4+ overflow)
  static constexpr int bins = (highest_decade - lowest_decade) * per_decade + 2;
  std::array<std::uint64_t, bins> count{};

  static int bin_of(double v) {
    if (v == 0) return 0;
    const double l = std::log10(v);
    if (l >= highest_decade) return bins - 1;
    const int i = static_cast<int>(std::floor((l - lowest_decade) * per_decade)) + 1;
    return i < 1 ? 1 : i;
  }
  /// The upper edge of bin i (0 for the zero bin, +inf for overflow).
  static double upper_edge(int i) {
    if (i == 0) return 0;
    if (i >= bins - 1) return std::numeric_limits<double>::infinity();
    return std::pow(10.0, lowest_decade + static_cast<double>(i) / per_decade);
  }
  void add(double v) { ++count[static_cast<std::size_t>(bin_of(v))]; }
  void merge(const Histogram& o) {
    for (std::size_t i = 0; i < count.size(); ++i) count[i] += o.count[i];
  }
};

/// One metric over many samples.
struct Statistic {
  std::uint64_t count = 0;      // finite values
  std::uint64_t nan_count = 0;  // NaN or Inf values (a method returning NaN): reported, never averaged
  double max = -1;              // -1: no finite value yet
  std::uint64_t worst_index = std::numeric_limits<std::uint64_t>::max();
  std::string worst_input;      // the input of the maximum (hex floats)
  ExactSum sum, sum_squares;
  Histogram histogram;

  /// Add a value of sample `index`; `describe` is called only when it becomes the maximum.
  template <class Describe>
  void add(double v, std::uint64_t index, Describe&& describe) {
    if (!std::isfinite(v)) {
      ++nan_count;
      if (max != std::numeric_limits<double>::infinity()) {  // a NaN is worse than any finite error
        max = std::numeric_limits<double>::infinity();
        worst_index = index;
        worst_input = describe();
      } else if (index < worst_index) {
        worst_index = index;
        worst_input = describe();
      }
      return;
    }
    ++count;
    sum.add(v);
    sum_squares.add(v * v);
    histogram.add(v);
    if (v > max || (v == max && index < worst_index)) {
      max = v;
      worst_index = index;
      worst_input = describe();
    }
  }
  void merge(const Statistic& o) {
    count += o.count;
    nan_count += o.nan_count;
    sum.merge(o.sum);
    sum_squares.merge(o.sum_squares);
    histogram.merge(o.histogram);
    if (o.max > max || (o.max == max && o.worst_index < worst_index)) {
      max = o.max;
      worst_index = o.worst_index;
      worst_input = o.worst_input;
    }
  }
  double mean() const { return count == 0 ? 0 : sum.value() / static_cast<double>(count); }
  double rms() const { return count == 0 ? 0 : std::sqrt(sum_squares.value() / static_cast<double>(count)); }
  /// Upper bound of the q-quantile (q in (0, 1]) of the finite values, from the histogram.
  double percentile(double q) const {
    if (count == 0) return 0;
    const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count)));
    std::uint64_t seen = 0;
    for (int i = 0; i < Histogram::bins; ++i) {
      seen += histogram.count[static_cast<std::size_t>(i)];
      if (seen >= rank) return std::min(Histogram::upper_edge(i), max);
    }
    return max;
  }
};

}  // namespace orientcheck::accuracy
