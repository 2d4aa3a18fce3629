#include "model/utility.h"
#include "model/test_util.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/error.h"
#include "model/geometry.h"

namespace dta {
namespace {

using C = Capability;

using testing_util::error_of;

class UtilityTest : public ::testing::Test {
 protected:
  UtilityTest() : data_(CapabilityData::load(DTA_DATA_DIR)), uf_(UtilityParams{}, data_) {}

  // rarities of the shipped survey, r_c = 1 - n_c / 296
  static constexpr double rEO = 1.0 - 296.0 / 296, rIR = 1.0 - 292.0 / 296, rSAR = 1.0 - 21.0 / 296,
                          rB = 1.0 - 10.0 / 296, rM = 1.0 - 135.0 / 296;
  // the default sigmoid: D_max 500, m 250, s 100
  static double sigmoid(double d) {
    return 1.0 / (1.0 + std::exp(-(2.0 / 100) * ((500.0 - d) - 250)));
  }

  CapabilityData data_;
  UtilityFunction uf_;
};

TEST(UtilityNames, OurNamesAndTheStudysClassNamesMapOntoTheSameKinds) {
  EXPECT_EQ(ProximityKind::Sigmoid, parse_proximity_kind("sigmoid"));
  EXPECT_EQ(ProximityKind::Sigmoid, parse_proximity_kind("SigmoidProximityCalculator"));
  EXPECT_EQ(ProximityKind::Linear, parse_proximity_kind("linear"));
  EXPECT_EQ(ProximityKind::Linear, parse_proximity_kind("LinearProximityCalculator"));
  EXPECT_EQ(PriorityKind::Linear, parse_priority_kind("linear"));
  EXPECT_EQ(PriorityKind::Linear, parse_priority_kind("LinearPriorityCalculator"));
  EXPECT_EQ(SuitabilityKind::Simple, parse_suitability_kind("simple"));
  EXPECT_EQ(SuitabilityKind::Simple, parse_suitability_kind("SimpleSuitabilityCalculator"));
  EXPECT_EQ(RarityKind::Simple, parse_rarity_kind("simple"));
  EXPECT_EQ(RarityKind::Simple, parse_rarity_kind("SimpleRarityCalculator"));
  // a Java package prefix, as the study's files may carry
  EXPECT_EQ(ProximityKind::Linear,
            parse_proximity_kind("edu.study.utility.LinearProximityCalculator"));
  // to_string gives our name
  EXPECT_EQ("sigmoid", to_string(ProximityKind::Sigmoid));
  EXPECT_EQ("linear", to_string(ProximityKind::Linear));
  EXPECT_EQ("linear", to_string(PriorityKind::Linear));
  EXPECT_EQ("simple", to_string(SuitabilityKind::Simple));
  EXPECT_EQ("simple", to_string(RarityKind::Simple));
  for (const auto& entry : proximity_kinds())
    EXPECT_EQ(entry.value, parse_proximity_kind(to_string(entry.value)));
  EXPECT_EQ("out of range", to_string(Eligibility::OutOfRange));
}

TEST(UtilityNames, UnknownNameListsTheValidOnes) {
  EXPECT_EQ(
      "unknown proximity calculator 'cubic' (valid: sigmoid, SigmoidProximityCalculator, linear, "
      "LinearProximityCalculator)",
      error_of([] { parse_proximity_kind("cubic"); }));
  EXPECT_EQ("unknown rarity calculator 'Simple' (valid: simple, SimpleRarityCalculator)",
            error_of([] { parse_rarity_kind("Simple"); }));
  EXPECT_NE("", error_of([] { parse_priority_kind(""); }));
  EXPECT_NE("", error_of([] { parse_suitability_kind("x."); }));
}

TEST(UtilityParams, DefaultsAreTheStudysFinalChoiceAndValid) {
  UtilityParams p;
  EXPECT_EQ(0.50, p.weights.proximity);
  EXPECT_EQ(0.17, p.weights.priority);
  EXPECT_EQ(0.17, p.weights.suitability);
  EXPECT_EQ(0.16, p.weights.rarity);
  EXPECT_EQ(500.0, p.d_max);
  EXPECT_EQ(250.0, p.sigmoid_m);
  EXPECT_EQ(100.0, p.sigmoid_s);
  EXPECT_NO_THROW(p.validate());
}

TEST(UtilityParams, WeightsNotSummingToOneNameTheSumAndTheFix) {
  UtilityParams p;
  p.weights = {0.50, 0.15, 0.16, 0.16};
  EXPECT_EQ(
      "utility weights sum to 0.97 (proximity 0.5 + priority 0.15 + suitability 0.16 + rarity "
      "0.16), not 1: "
      "correct them, or ask for normalisation (--normalize-weights) to scale them to sum to 1",
      error_of([&] { p.validate(); }));
  // the fix: normalised weights are the same ratios and valid
  p.weights = p.weights.normalized();
  EXPECT_DOUBLE_EQ(0.50 / 0.97, p.weights.proximity);
  EXPECT_DOUBLE_EQ(0.15 / 0.97, p.weights.priority);
  EXPECT_DOUBLE_EQ(0.16 / 0.97, p.weights.suitability);
  EXPECT_DOUBLE_EQ(0.16 / 0.97, p.weights.rarity);
  EXPECT_NO_THROW(p.validate());
  // within 1e-6 of 1 is accepted
  p.weights = {0.5 + 5e-7, 0.17, 0.17, 0.16};
  EXPECT_NO_THROW(p.validate());
  p.weights = {0.5 + 2e-6, 0.17, 0.17, 0.16};
  EXPECT_NE("", error_of([&] { p.validate(); }));
}

TEST(UtilityParams, EachBadFieldIsNamed) {
  UtilityParams p;
  p.weights = {0.6, -0.1, 0.34, 0.16};
  EXPECT_EQ("utility weights.priority = -0.1 is negative", error_of([&] { p.validate(); }));
  p = {};
  p.weights.rarity = NAN;
  EXPECT_EQ("utility weights.rarity is not a finite number", error_of([&] { p.validate(); }));
  p = {};
  p.d_max = 0.0;
  EXPECT_EQ("utility d_max = 0 must be a positive number", error_of([&] { p.validate(); }));
  p = {};
  p.sigmoid_s = -1.0;
  EXPECT_EQ("utility sigmoid_s = -1 must be a positive number", error_of([&] { p.validate(); }));
  p = {};
  p.sigmoid_m = INFINITY;
  EXPECT_EQ("utility sigmoid_m is not a finite number", error_of([&] { p.validate(); }));
  // the function validates its parameters
  CapabilityData data = CapabilityData::load(DTA_DATA_DIR);
  p = {};
  p.d_max = -5;
  EXPECT_NE("", error_of([&] { UtilityFunction(p, data); }));
  UtilityWeights zero{0, 0, 0, 0};
  EXPECT_NE("", error_of([&] { zero.normalized(); }));
}

TEST_F(UtilityTest, SingleCapabilitySuitabilityIsTheMatrixEntry) {
  for (Capability r : kAllCapabilities) {
    for (Capability t : kAllCapabilities) {
      EXPECT_EQ(data_.suitability(r, t), uf_.suitability(CapabilitySet{r}, CapabilitySet{t}));
      // a single capability: R is the rarity of the robot's only tool
      EXPECT_DOUBLE_EQ(data_.rarity(r), uf_.rarity(CapabilitySet{r}, CapabilitySet{t}));
    }
  }
}

TEST_F(UtilityTest, MultiCapabilitySuitabilityIsMinOverNeedsOfBestTool) {
  // robot EO for task EO+IR: s_EO = S[EO][EO] = 1, s_IR = S[EO][IR] = 0.25; min = 0.25
  EXPECT_EQ(std::min(1.0, 0.25),
            uf_.suitability({C::ElectroOptical}, {C::ElectroOptical, C::InfraRed}));
  // robot EO+IR for task SAR: max(S[EO][SAR] = 0.25, S[IR][SAR] = 0.5) = 0.5
  EXPECT_EQ(std::max(0.25, 0.5), uf_.suitability({C::ElectroOptical, C::InfraRed}, {C::SarRadar}));
  // robot IR+BOMB for task EO+BOMB: s_EO = max(0.5, -1), s_B = max(-1, 1); min(0.5, 1)
  EXPECT_EQ(std::min(0.5, 1.0),
            uf_.suitability({C::InfraRed, C::Bomb}, {C::ElectroOptical, C::Bomb}));
  // robot EO for task EO+BOMB: s_B = -1, so S = -1 whatever EO gives
  EXPECT_EQ(-1.0, uf_.suitability({C::ElectroOptical}, {C::ElectroOptical, C::Bomb}));
  // robot BOMB+MISSILE for task MISSILE: max(S[B][M] = 0.25, S[M][M] = 1) = 1
  EXPECT_EQ(1.0, uf_.suitability({C::Bomb, C::Missile}, {C::Missile}));
}

TEST_F(UtilityTest, MultiCapabilityRarityUsesTheToolTheRobotWouldUse) {
  // robot IR+BOMB for task EO+BOMB: EO is served by IR, BOMB by BOMB: mean of r_IR and r_B
  EXPECT_DOUBLE_EQ((rIR + rB) / 2,
                   uf_.rarity({C::InfraRed, C::Bomb}, {C::ElectroOptical, C::Bomb}));
  // robot BOMB+MISSILE: for BOMB it uses BOMB (1 > 0.25), for MISSILE it uses MISSILE
  EXPECT_DOUBLE_EQ(rB, uf_.rarity({C::Bomb, C::Missile}, {C::Bomb}));
  EXPECT_DOUBLE_EQ(rM, uf_.rarity({C::Bomb, C::Missile}, {C::Missile}));
  EXPECT_DOUBLE_EQ((rB + rM) / 2, uf_.rarity({C::Bomb, C::Missile}, {C::Bomb, C::Missile}));
  // robot EO+SAR for task IR: S[EO][IR] = 0.25 < S[SAR][IR] = 0.5, so SAR is used
  EXPECT_DOUBLE_EQ(rSAR, uf_.rarity({C::ElectroOptical, C::SarRadar}, {C::InfraRed}));
}

TEST_F(UtilityTest, RarityTieInTheArgmaxGoesToTheCommonerTool) {
  // robot IR+SAR for task EO: S[IR][EO] = S[SAR][EO] = 0.5, a tie; r_IR = 4/296 < r_SAR = 275/296
  ASSERT_EQ(data_.suitability(C::InfraRed, C::ElectroOptical),
            data_.suitability(C::SarRadar, C::ElectroOptical));
  EXPECT_DOUBLE_EQ(rIR, uf_.rarity({C::InfraRed, C::SarRadar}, {C::ElectroOptical}));
  // robot EO+IR for task SAR... no tie (0.25 vs 0.5); robot IR+SAR for task EO+SAR: EO tie -> IR,
  // SAR -> SAR
  EXPECT_DOUBLE_EQ((rIR + rSAR) / 2,
                   uf_.rarity({C::InfraRed, C::SarRadar}, {C::ElectroOptical, C::SarRadar}));
  // all tools unsuitable (-1 each): the tie still goes to the commonest
  EXPECT_DOUBLE_EQ(rM, uf_.rarity({C::Bomb, C::Missile}, {C::Chemical}));
}

TEST_F(UtilityTest, ProximitySigmoidAndLinear) {
  for (double d : {0.0, 100.0, 141.4213562373095, 250.0, 499.0, 500.0, 700.0}) {
    EXPECT_DOUBLE_EQ(sigmoid(d), uf_.proximity(d)) << d;
  }
  EXPECT_DOUBLE_EQ(0.5, uf_.proximity(250.0));  // (D_max - d) - m = 0
  UtilityParams lin;
  lin.proximity = ProximityKind::Linear;
  UtilityFunction linear(lin, data_);
  EXPECT_DOUBLE_EQ(1.0 - 100.0 / 500, linear.proximity(100.0));
  EXPECT_DOUBLE_EQ(1.0, linear.proximity(0.0));
  EXPECT_DOUBLE_EQ(0.0, linear.proximity(500.0));
  EXPECT_DOUBLE_EQ(0.0, linear.proximity(650.0));  // max(0, ...)
  // other m and s move the sigmoid
  UtilityParams ms;
  ms.sigmoid_m = 125;
  ms.sigmoid_s = 50;
  UtilityFunction shifted(ms, data_);
  EXPECT_DOUBLE_EQ(1.0 / (1.0 + std::exp(-(2.0 / 50) * ((500.0 - 300) - 125))),
                   shifted.proximity(300));
}

TEST_F(UtilityTest, PriorityIsOneOverP) {
  for (int p = 1; p <= 5; ++p) EXPECT_DOUBLE_EQ(1.0 / p, uf_.priority(p));
}

TEST_F(UtilityTest, EvaluateGivesTheWeightedSumForAnEligiblePair) {
  const double d = 100.0;
  UtilityTerms t = uf_.evaluate({C::Bomb}, {C::Bomb}, 2, d, 1500.0);
  EXPECT_EQ(Eligibility::Eligible, t.eligibility);
  EXPECT_DOUBLE_EQ(sigmoid(d), t.proximity);
  EXPECT_DOUBLE_EQ(1.0 / 2, t.priority);
  EXPECT_DOUBLE_EQ(1.0, t.suitability);
  EXPECT_DOUBLE_EQ(rB, t.rarity);
  EXPECT_DOUBLE_EQ(0.5 * sigmoid(d) + 0.17 * (1.0 / 2) + 0.17 * 1.0 + 0.16 * rB, t.total);
  // the static part is everything but proximity
  EXPECT_DOUBLE_EQ(0.17 * (1.0 / 2) + 0.17 * 1.0 + 0.16 * rB,
                   uf_.static_part({C::Bomb}, {C::Bomb}, 2));
  EXPECT_DOUBLE_EQ(t.total, 0.5 * t.proximity + uf_.static_part({C::Bomb}, {C::Bomb}, 2));

  // a multi-capability pair: robot IR+BOMB, task EO+BOMB, priority 3 at d = 300, linear proximity
  UtilityParams lin;
  lin.proximity = ProximityKind::Linear;
  UtilityFunction linear(lin, data_);
  UtilityTerms m =
      linear.evaluate({C::InfraRed, C::Bomb}, {C::ElectroOptical, C::Bomb}, 3, 300.0, 1000.0);
  EXPECT_EQ(Eligibility::Eligible, m.eligibility);
  EXPECT_DOUBLE_EQ(
      0.5 * (1.0 - 300.0 / 500) + 0.17 * (1.0 / 3) + 0.17 * 0.5 + 0.16 * ((rIR + rB) / 2), m.total);
}

TEST_F(UtilityTest, EligibilityRulesGiveZeroAndTheReason) {
  // unsuitable: S = -1 (EO robot, BOMB task); the terms are still reported
  UtilityTerms u = uf_.evaluate({C::ElectroOptical}, {C::Bomb}, 1, 10.0, 1500.0);
  EXPECT_EQ(Eligibility::Unsuitable, u.eligibility);
  EXPECT_EQ(0.0, u.total);
  EXPECT_EQ(-1.0, u.suitability);
  EXPECT_DOUBLE_EQ(sigmoid(10.0), u.proximity);
  // out of range: d > D_max; d = D_max is still in range
  EXPECT_EQ(Eligibility::OutOfRange,
            uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 500.001, 1500.0).eligibility);
  EXPECT_EQ(0.0, uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 500.001, 1500.0).total);
  EXPECT_EQ(Eligibility::Eligible,
            uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 500.0, 1500.0).eligibility);
  // out of energy: d > remaining energy; d = energy is reachable
  EXPECT_EQ(Eligibility::OutOfEnergy,
            uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 120.0, 119.5).eligibility);
  EXPECT_EQ(0.0, uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 120.0, 119.5).total);
  EXPECT_EQ(Eligibility::Eligible, uf_.evaluate({C::Bomb}, {C::Bomb}, 1, 120.0, 120.0).eligibility);
  // unsuitability is reported first even when also out of range
  EXPECT_EQ(Eligibility::Unsuitable,
            uf_.evaluate({C::Chemical}, {C::Bomb}, 1, 900.0, 0.0).eligibility);
}

TEST(UtilityEligibility, SuitabilityZeroIsNotEligible) {
  // a matrix where EO serves IR with exactly 0: "S > 0" is strict
  std::array<std::array<double, kCapabilityCount>, kCapabilityCount> m{};
  for (auto& row : m) row.fill(-1.0);
  m[index_of(C::ElectroOptical)][index_of(C::ElectroOptical)] = 1.0;
  m[index_of(C::ElectroOptical)][index_of(C::InfraRed)] = 0.0;
  CapabilityData data({{"A", CapabilitySet{C::ElectroOptical}, 1}}, m);
  UtilityFunction uf(UtilityParams{}, data);
  EXPECT_EQ(Eligibility::Unsuitable,
            uf.evaluate({C::ElectroOptical}, {C::InfraRed}, 1, 1.0, 10.0).eligibility);
  EXPECT_EQ(Eligibility::Eligible,
            uf.evaluate({C::ElectroOptical}, {C::ElectroOptical}, 1, 1.0, 10.0).eligibility);
}

TEST_F(UtilityTest, RarityVerificationScenarioPrefersTheBombTask) {
  // docs/model.md#verification-scenarios rarity: robot BOMB+MISSILE at (200,200); T1 BOMB at (100,100), T2 MISSILE at (300,300)
  const double d1 = distance({200, 200}, {100, 100}), d2 = distance({200, 200}, {300, 300});
  ASSERT_EQ(d1, d2);
  const CapabilitySet robot{C::Bomb, C::Missile};
  const double u1 = uf_.evaluate(robot, {C::Bomb}, 1, d1, 1500).total;
  const double u2 = uf_.evaluate(robot, {C::Missile}, 1, d2, 1500).total;
  EXPECT_DOUBLE_EQ(0.5 * sigmoid(d1) + 0.17 * 1.0 + 0.17 * 1.0 + 0.16 * rB, u1);
  EXPECT_DOUBLE_EQ(0.5 * sigmoid(d2) + 0.17 * 1.0 + 0.17 * 1.0 + 0.16 * rM, u2);
  // the difference is the rarity term alone: 0.16 (r_B - r_M) = 0.16 * 125/296
  EXPECT_NEAR(0.16 * (125.0 / 296), u1 - u2, 1e-12);
  EXPECT_TRUE(utility_better(u1, TaskId{0}, u2, TaskId{1}));
}

TEST_F(UtilityTest, CapabilityVerificationScenarioPrefersTheExactMatch) {
  // docs/model.md#verification-scenarios capability: robot EO; T1 needs EO (S = 1), T2 needs IR (S = 0.25), same distance
  const double d = distance({200, 200}, {100, 100});
  const double u1 = uf_.evaluate({C::ElectroOptical}, {C::ElectroOptical}, 1, d, 1500).total;
  const double u2 = uf_.evaluate({C::ElectroOptical}, {C::InfraRed}, 1, d, 1500).total;
  EXPECT_NEAR(0.17 * (1.0 - 0.25) + 0.16 * (rEO - rEO), u1 - u2, 1e-12);
  EXPECT_GT(u2, 0.0);  // T2 is still eligible, so it is done next
}

TEST(UtilityTie, HigherUtilityWinsAndNearTiesGoToTheLowerId) {
  EXPECT_TRUE(utility_better(0.6, TaskId{5}, 0.5, TaskId{1}));
  EXPECT_FALSE(utility_better(0.5, TaskId{1}, 0.6, TaskId{5}));
  EXPECT_TRUE(utility_better(0.5, TaskId{1}, 0.5 + 1e-13, TaskId{2}));  // within 1e-12: a tie
  EXPECT_FALSE(utility_better(0.5 + 1e-13, TaskId{2}, 0.5, TaskId{1}));
  EXPECT_FALSE(utility_better(0.5, TaskId{1}, 0.5 + 1e-11, TaskId{2}));  // beyond: the higher wins
  EXPECT_FALSE(utility_better(0.5, TaskId{3}, 0.5, TaskId{3}));          // not better than itself
}

}  // namespace
}  // namespace dta
