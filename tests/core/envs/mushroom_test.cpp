#include "core/envs/mushroom.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace swarm::core::envs {
namespace {

std::string ReadDataset() {
  std::ifstream in(BNL_SOURCE_DIR "/data/mushroom/agaricus-lepiota.data", std::ios::binary);
  EXPECT_TRUE(in.good()) << "dataset missing";
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Expects ParseMushroom(text) to throw a message that contains every fragment.
void ExpectParseError(const std::string& text, const std::string& fragment) {
  try {
    ParseMushroom(text);
    FAIL() << "no error for input \"" << text << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message \"" << e.what() << "\" lacks \"" << fragment << "\"";
  }
}

TEST(MushroomParse, FullDatasetHasPaperShape) {
  const MushroomData data = ParseMushroom(ReadDataset());
  EXPECT_EQ(data.Rows(), 8124);
  EXPECT_EQ(data.Dims(), 117);
  int edible = 0;
  for (bool e : data.edible) edible += e ? 1 : 0;
  EXPECT_EQ(edible, 4208);
  EXPECT_EQ(data.Rows() - edible, 3916);
  // One-hot: exactly one active value per attribute in every row.
  for (int i = 0; i < data.Rows(); ++i) {
    ASSERT_FLOAT_EQ(data.contexts.row(i).sum(), static_cast<float>(kMushroomAttributes));
  }
  EXPECT_TRUE(((data.contexts.array() == 0.0f) || (data.contexts.array() == 1.0f)).all());
}

TEST(MushroomParse, SyntheticEncodingFollowsValueOrder) {
  // Attribute 1 takes values {b, x}; attribute 2 only {s}; the others only {a} or {?}.
  const std::string filler = ",a,a,a,a,a,a,a,a,a,a,a,a,a,a,a,a,a,a,a,?";
  const std::string text = "p,x,s" + filler + "\r\ne,b,s" + filler + "\n\n";
  const MushroomData data = ParseMushroom(text);
  ASSERT_EQ(data.Rows(), 2);
  ASSERT_EQ(data.Dims(), 2 + 1 + 20);
  EXPECT_FALSE(data.edible[0]);
  EXPECT_TRUE(data.edible[1]);
  // 'b' < 'x', so column 0 is b and column 1 is x.
  EXPECT_EQ(data.contexts(0, 0), 0.0f);
  EXPECT_EQ(data.contexts(0, 1), 1.0f);
  EXPECT_EQ(data.contexts(1, 0), 1.0f);
  EXPECT_EQ(data.contexts(1, 1), 0.0f);
  EXPECT_EQ(data.contexts.col(2).sum(), 2.0f);
}

TEST(MushroomParse, RejectsBadInput) {
  const std::string good = ReadDataset().substr(0, 46);  // the first record and its newline
  ExpectParseError("", "empty");
  ExpectParseError("\n  \n", "empty");
  ExpectParseError(good + "e,x,s,y,t", "line 2");
  ExpectParseError(good + "e,x,s,y,t", "truncated");
  ExpectParseError(good + good + "q" + good.substr(1), "line 3: class");
  ExpectParseError(good + "e,xx" + good.substr(3), "exactly one character");
  ExpectParseError(good + "e,,s", "line 2: field 2");
  ExpectParseError(good.substr(0, 45) + ",y\n", "more than 23");
  ExpectParseError(std::string("e,\x01") + good.substr(3), "not printable");
}

TEST(MushroomBandit, RewardsOracleAndPseudoRegret) {
  const MushroomData data = ParseMushroom(ReadDataset());
  const MushroomBandit env(data);
  math::Rng rng(7);
  for (int i = 0; i < data.Rows(); i += 97) {
    const bool edible = data.edible[i];
    EXPECT_EQ(env.OracleAction(i), edible ? kEat : kNoEat);
    EXPECT_EQ(env.ExpectedReward(i, kNoEat), 0.0);
    EXPECT_EQ(env.ExpectedReward(i, kEat), edible ? 1.0 : -3.0);
    EXPECT_EQ(env.PseudoRegret(i, env.OracleAction(i)), 0.0);
    EXPECT_EQ(env.PseudoRegret(i, 1 - env.OracleAction(i)), edible ? 1.0 : 3.0);
    EXPECT_EQ(env.SampleReward(i, kNoEat, rng), 0.0);
  }
  // Eating rewards are N(mean, 1): check the sample mean and variance for one record of each class.
  for (const bool want_edible : {true, false}) {
    int index = 0;
    while (data.edible[index] != want_edible) ++index;
    const int n = 20000;
    double sum = 0.0, sum_sq = 0.0;
    for (int k = 0; k < n; ++k) {
      const double r = env.SampleReward(index, kEat, rng);
      sum += r;
      sum_sq += r * r;
    }
    const double mean = sum / n;
    const double var = sum_sq / n - mean * mean;
    EXPECT_NEAR(mean, want_edible ? 1.0 : -3.0, 5.0 * std::sqrt(1.0 / n));
    EXPECT_NEAR(var, 1.0, 0.05);
  }
}

TEST(MushroomBandit, UniformPolicyPseudoRegretMatchesClassBalance) {
  const MushroomData data = ParseMushroom(ReadDataset());
  const MushroomBandit env(data);
  // Expected per-step pseudo-regret of a uniform policy: 0.5 * (P(e) * 1 + P(p) * 3).
  const double expected = 0.5 * (4208.0 * 1.0 + 3916.0 * 3.0) / 8124.0;
  double exact = 0.0;
  for (int i = 0; i < env.Rows(); ++i) {
    exact += 0.5 * (env.PseudoRegret(i, kNoEat) + env.PseudoRegret(i, kEat));
  }
  EXPECT_NEAR(exact / env.Rows(), expected, 1e-12);
  math::Rng rng(11);
  const int n = 40000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const int i = env.SampleContext(rng);
    ASSERT_GE(i, 0);
    ASSERT_LT(i, env.Rows());
    sum += env.PseudoRegret(i, k % 2);
  }
  EXPECT_NEAR(sum / n, expected, 0.03);
}

TEST(MushroomBandit, RejectsEmptyData) {
  const MushroomData empty;
  EXPECT_THROW(MushroomBandit{empty}, std::invalid_argument);
}

}  // namespace
}  // namespace swarm::core::envs
