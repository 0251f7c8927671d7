// Potentials by name: every registered law passes the design check's potential rows; the paper's
// two are (23) and (24) exactly; parameters come from `controller.law`; bad potentials fail the
// right row; and a potential added in the test tree (support/quartic_potential.cc, one
// registration line below) runs through configuration, the controller and the messages.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment/experiment.h"
#include "experiment/system_config.h"
#include "imp/config_node.h"
#include "imp/design_check.h"
#include "imp/error.h"
#include "imp/potential_registry.h"
#include "impedance_controller/controller_messages.h"
#include "impedance_controller/impedance_controller.h"

namespace imp {
namespace test {
std::shared_ptr<const Potential> MakeQuartic(const ConfigNode* params);
}  // namespace test
namespace {

const ImpedanceGains kTable3;

// The registration line of docs/design.md, for the test tree's potential.
const bool kQuarticRegistered =
    (RegisterLaw({"quartic", "Quartic (test)", test::MakeQuartic}), true);

const CheckRow& Row(const std::vector<CheckRow>& rows, const std::string& name) {
  for (const CheckRow& r : rows) {
    if (r.name == name) return r;
  }
  ADD_FAILURE() << "no row " << name;
  static const CheckRow none;
  return none;
}

std::vector<CheckRow> CheckOf(const Law& law, ImpedanceGains g = kTable3, double h_s = 0.0025) {
  DesignCheckSetup s;
  s.law = law;
  s.gains = g;
  s.loop.h_s = h_s;
  return CheckDesign(s);
}

TEST(Potentials, EveryRegisteredLawPassesTheDesignCheck) {
  ASSERT_TRUE(kQuarticRegistered);
  for (const LawEntry& e : RegisteredLaws()) {
    const std::vector<CheckRow> rows = CheckOf(ParseLaw(e.name));
    EXPECT_EQ(FailedRows(rows), "") << e.name;
    EXPECT_EQ(e.make == nullptr, e.name == "hogan");
  }
}

TEST(Potentials, ThePapersTwoAreEquations23And24) {
  const Law pd = ParseLaw("pd"), tanhd = ParseLaw("tanhd");
  for (const Vec2& xi : {Vec2(0.01, -0.02), Vec2(1.5, 0.3), Vec2(-40, 2)}) {
    EXPECT_EQ(pd.potential->Gradient(kTable3.Kp, xi), kTable3.Kp * xi);
    EXPECT_EQ(pd.potential->Value(kTable3.Kp, xi), 0.5 * xi.dot(kTable3.Kp * xi));
    EXPECT_EQ(tanhd.potential->Gradient(kTable3.Kp, xi), kTable3.Kp * xi.array().tanh().matrix());
    const double lncosh = 600 * std::log(std::cosh(xi(0))) + 600 * std::log(std::cosh(xi(1)));
    EXPECT_NEAR(tanhd.potential->Value(kTable3.Kp, xi), lncosh, 1e-9 * (1 + lncosh));
  }
}

TEST(Potentials, HessiansAndBoundsAreThoseOfTheShapes) {
  for (const LawEntry& e : RegisteredLaws()) {
    if (e.make == nullptr) continue;
    const Law law = ParseLaw(e.name);
    EXPECT_LT((law.potential->Hessian(kTable3.Kp, Vec2::Zero()) - kTable3.Kp).norm(), 1e-6)
        << e.name << ": every shipped potential has stiffness Kp at xi = 0";
  }
  const Law sat = ParseLaw("sat_pd");
  EXPECT_EQ(sat.potential->GradientBound(kTable3.Kp), Vec2(12, 12));  // kp δ = 600 · 0.02 N
  EXPECT_EQ(sat.potential->Gradient(kTable3.Kp, Vec2(5, -5)), Vec2(12, -12));
  const Law huber = ParseLaw("pseudo_huber");
  EXPECT_LT(huber.potential->Gradient(kTable3.Kp, Vec2(1e3, 0))(0), 12.0);
  EXPECT_GT(huber.potential->Gradient(kTable3.Kp, Vec2(1e3, 0))(0), 11.99);
  const Law blend = ParseLaw("blend");  // default: ln cosh along x, quadratic along y
  EXPECT_EQ(blend.potential->Gradient(kTable3.Kp, Vec2(2, 2)),
            Vec2(600 * std::tanh(2.0), 600 * 2.0));
}

ConfigNode Yaml(const std::string& text) {
  return ConfigNode::LoadString("law: " + text, "law.yaml")["law"];
}

TEST(Potentials, ParametersComeFromTheConfiguration) {
  const Law sat = LoadLaw(Yaml("{name: sat_pd, params: {delta_m: [0.01, 0.03]}}"));
  EXPECT_EQ(sat.name, "sat_pd");
  EXPECT_EQ(sat.potential->GradientBound(kTable3.Kp), Vec2(6, 18));
  EXPECT_EQ(LoadLaw(Yaml("tanhd")).name, "tanhd");  // the old scalar form
  const auto error = [](const std::string& text) {
    try {
      LoadLaw(Yaml(text));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{name: sat_pd, params: {delta_m: -1}}").find("law.yaml:1:"), std::string::npos);
  EXPECT_NE(error("{name: sat_pd, params: {delta_m: -1}}").find("must lie in (0"),
            std::string::npos);
  EXPECT_NE(error("{name: sat_pd, params: {width: 1}}").find("width"), std::string::npos);
  EXPECT_NE(error("{name: hogan, params: {a: 1}}").find("takes no params"), std::string::npos);
  EXPECT_NE(error("pid").find("unknown control law 'pid' (expected pd, tanhd, hogan"),
            std::string::npos);
  EXPECT_NE(error("{name: blend, params: {quadratic_weight: 1.5}}").find("[0, 1]"),
            std::string::npos);
}

// Deliberately bad potentials: each fails its own row.
class Indefinite final : public Potential {  // saddle: ½ (kp ξ₀² − kp ξ₁²)
 public:
  double Value(const Mat2& K, const Vec2& x) const override {
    return 0.5 * (K(0, 0) * x(0) * x(0) - K(1, 1) * x(1) * x(1));
  }
  Vec2 Gradient(const Mat2& K, const Vec2& x) const override {
    return Vec2(K(0, 0) * x(0), -K(1, 1) * x(1));
  }
  Vec2 GradientBound(const Mat2&) const override { return Vec2::Constant(INFINITY); }
  double HessianBound(const Mat2& K) const override { return K.maxCoeff(); }
};
class WrongSign final : public Potential {  // U_p = ½ ξᵀ Kp ξ with ∇ written as −Kp ξ
 public:
  double Value(const Mat2& K, const Vec2& x) const override { return 0.5 * x.dot(K * x); }
  Vec2 Gradient(const Mat2& K, const Vec2& x) const override { return -(K * x); }
  Vec2 GradientBound(const Mat2&) const override { return Vec2::Constant(INFINITY); }
  double HessianBound(const Mat2& K) const override { return K.maxCoeff(); }
};

Law LawOf(std::shared_ptr<const Potential> p) { return {"bad", "bad", p, p}; }

TEST(Potentials, AnIndefinitePotentialFailsPositivity) {
  const std::vector<CheckRow> rows = CheckOf(LawOf(std::make_shared<Indefinite>()));
  EXPECT_FALSE(Row(rows, "potential_positive").pass);
  EXPECT_TRUE(Row(rows, "gradient_consistent").pass);
  EXPECT_TRUE(Row(rows, "potential_zero").pass);
}

TEST(Potentials, AWrongGradientSignFailsTheOutwardRowAndConsistency) {
  const std::vector<CheckRow> rows = CheckOf(LawOf(std::make_shared<WrongSign>()));
  EXPECT_TRUE(Row(rows, "potential_positive").pass);
  EXPECT_FALSE(Row(rows, "gradient_outward").pass);
  EXPECT_FALSE(Row(rows, "gradient_consistent").pass);
}

TEST(Potentials, KvNotAboveMdFailsEquation33Only) {
  ImpedanceGains g = kTable3;
  g.Kv = Vec2(2, 2).asDiagonal();  // = Md
  const std::vector<CheckRow> rows = CheckOf(ParseLaw("tanhd"), g);
  EXPECT_FALSE(Row(rows, "eq33").pass);
  EXPECT_TRUE(Row(rows, "gains_positive").pass);
  EXPECT_TRUE(Row(rows, "potential_positive").pass);
  EXPECT_FALSE(CheckOf(ParseLaw("hogan"), g).empty());
  EXPECT_EQ(FailedRows(CheckOf(ParseLaw("hogan"), g)), "");  // (33) is not Hogan's condition
}

TEST(Potentials, APeriodBeyondTheSampledLimitFailsThoseRows) {
  const std::vector<CheckRow> ok = CheckOf(ParseLaw("pd"));
  const double h_max = Row(ok, "sampled_h_max").value;
  ASSERT_GT(h_max, 0.0025);
  const std::vector<CheckRow> rows = CheckOf(ParseLaw("pd"), kTable3, 1.05 * h_max);
  EXPECT_FALSE(Row(rows, "sampled_radius").pass);
  EXPECT_FALSE(Row(rows, "sampled_h_max").pass);
  EXPECT_TRUE(Row(rows, "eq33").pass);
  EXPECT_TRUE(Row(CheckOf(ParseLaw("pd"), kTable3, 0.95 * h_max), "sampled_radius").pass);
}

// The test tree's potential, end to end: configuration, the in-process run, the message.
// ControllerState.law: every shipped law has its enumerator in the IDL and every enumerator but
// LAW_OTHER names a shipped law (the test tree's quartic is the LAW_OTHER case).
TEST(Potentials, TheIdlEnumListsTheShippedLaws) {
  for (const LawEntry& law : RegisteredLaws()) {
    if (law.name == "quartic") continue;
    EXPECT_TRUE(msg::EnumFromName<msg::Law>(law.name).has_value())
        << law.name << " has no enumerator LAW_... in idl/impedance.idl";
  }
  for (const char* name : msg::EnumTraits<msg::Law>::kNames) {
    if (std::string(name) != "other") {
      EXPECT_NE(FindLaw(name), nullptr) << name;
    }
  }
  EXPECT_EQ(FindLaw("other"), nullptr);  // would be ambiguous with LAW_OTHER
}

TEST(Potentials, APotentialAddedInTheTestTreeRuns) {
  std::ifstream in(IMP_DEFAULT_CONFIG);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "  law: pd";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(), "  law: {name: quartic, params: {c_m: 0.05}}");
  const std::string path = ::testing::TempDir() + "/imp_potential_quartic.yaml";
  std::ofstream(path) << yaml;
  const SystemConfig c = LoadSystemConfig(path, "ideal");
  ASSERT_EQ(c.controller.law.name, "quartic");
  const RunMetrics m = RunExperiment(c, c.controller.law);
  EXPECT_LT(m.xi_L2_m, 1e-3);  // like every law under the ideal profile
  EXPECT_GT(m.f_max_N, 1.0);
  ControllerOutput out;
  // A law registered outside the IDL's enum: LAW_OTHER on the wire, named by law_name.
  const msg::ControllerState state = wire::ToMessage(out, c.controller.law, 0.0);
  EXPECT_EQ(state.law, msg::Law::kOther);
  EXPECT_EQ(state.law_name, "quartic");
}

}  // namespace
}  // namespace imp
