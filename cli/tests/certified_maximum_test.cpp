// cli/tests/certified_maximum_test.cpp — no reported maximum lies outside its own certificate
// (issue 13): in every result of every accuracy JSON named on the command line that carries an
// angle_error_max_certified enclosure, lower <= angle_error_max <= upper. Before, 538 of the 727
// committed results (rounding and search studies) reported the engine's cheap-reference value,
// up to 3.5e-4 relative outside the MPFI enclosure of the same error.
//   certified_maximum_test FILE.json...   (CTest: reports/accuracy.json and a fresh small run)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> files;

TEST(CertifiedMaximum, EveryReportedMaximumLiesInsideItsEnclosure) {
  ASSERT_FALSE(files.empty()) << "no accuracy JSON named on the command line";
  for (const std::string& path : files) {
    std::ifstream in(path);
    ASSERT_TRUE(in) << "cannot read " << path;
    const nlohmann::json doc = nlohmann::json::parse(in);
    int certified = 0, outside = 0;
    for (const nlohmann::json& r : doc.at("results")) {
      if (!r.contains("angle_error_max_certified")) continue;
      ++certified;
      const nlohmann::json& c = r.at("angle_error_max_certified");
      const std::string what = path + ": " + r.at("method").get<std::string>() + " " + r.at("precision").get<std::string>() + " " +
                               r.at("study").get<std::string>() + " " + r.at("range").get<std::string>();
      ASSERT_TRUE(r.at("angle_error_max").is_number()) << what << ": a certified maximum that is not a number";
      const double v = r.at("angle_error_max").get<double>(), lo = c.at("lower").get<double>(), hi = c.at("upper").get<double>();
      EXPECT_LE(lo, hi) << what;
      if (!(lo <= v && v <= hi)) {
        ++outside;
        ADD_FAILURE() << what << ": angle_error_max " << v << " outside its certificate [" << lo << ", " << hi << "]";
      }
    }
    // A run with no certificate at all would make this test vacuous.
    EXPECT_GT(certified, 0) << path << " has no certified result";
    std::cout << path << ": " << certified << " certified results, " << outside << " outside their enclosure\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) files.emplace_back(argv[i]);
  return RUN_ALL_TESTS();
}
