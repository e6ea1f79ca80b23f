// Parameter declaration, strict conversion from YAML and range checks.
#include <gtest/gtest.h>

#include "bedload/core/component.hpp"
#include "bedload/core/params.hpp"
#include "bedload/workflow/yaml_values.hpp"

namespace bedload {
namespace {

ParamDecl exampleDecl() {
  ParamDecl decl("example");
  decl.addDouble("restitution", "normal restitution").unit("1").defaultValue(0.5).greaterThan(0.0).atMost(1.0);
  decl.addInt("layers", "count").defaultValue(std::int64_t{2}).atLeast(1);
  decl.addChoice("buoyancy", {"normal_to_bed", "full"}, "buoyancy").defaultValue(std::string("normal_to_bed"));
  decl.addDouble("diameter", "grain diameter").unit("m").greaterThan(0.0);
  decl.addVector3("gravity", "gravity").unit("m/s^2").defaultValue(Eigen::Vector3d(0, 0, -9.81));
  decl.addDoubleList("depths", "depths").unit("m").defaultValue(std::vector<double>{}).atLeast(0.0);
  decl.addReference("drag", Kind::DragClosure, "drag closure");
  decl.addBool("flag", "a flag").defaultValue(true);
  return decl;
}

std::optional<ParamValue> convert(const std::string& name, const std::string& yaml, std::string& error) {
  const ParamDecl decl = exampleDecl();
  return convertValue(*decl.find(name), YAML::Load(yaml), error);
}

TEST(Params, DeclarationKeepsOrderAndDefaults) {
  const ParamDecl decl = exampleDecl();
  ASSERT_EQ(decl.names().size(), 8u);
  EXPECT_EQ(decl.names().front(), "restitution");
  EXPECT_FALSE(decl.find("restitution")->required());
  EXPECT_TRUE(decl.find("diameter")->required());
  EXPECT_EQ(decl.find("restitution")->rangeText(), "(0, 1]");
}

TEST(Params, DuplicateDeclarationIsRefused) {
  ParamDecl decl;
  decl.addDouble("x", "first");
  EXPECT_THROW(decl.addInt("x", "second"), std::logic_error);
}

TEST(Params, StrictScalarConversion) {
  std::string error;
  EXPECT_EQ(std::get<double>(*convert("restitution", "0.25", error)), 0.25);
  EXPECT_EQ(std::get<double>(*convert("restitution", "1e-3", error)), 1e-3) << "YAML 1.2 floats without a dot";
  EXPECT_FALSE(convert("restitution", "'0.25'", error)) << "a quoted scalar is a string";
  EXPECT_NE(error.find("expected a number"), std::string::npos);
  EXPECT_FALSE(convert("restitution", "abc", error));
  EXPECT_EQ(std::get<std::int64_t>(*convert("layers", "3", error)), 3);
  EXPECT_FALSE(convert("layers", "2.5", error));
  EXPECT_FALSE(convert("flag", "yes", error)) << "only true/false are booleans";
  EXPECT_TRUE(std::get<bool>(*convert("flag", "true", error)));
  EXPECT_EQ(std::get<Eigen::Vector3d>(*convert("gravity", "[1, 2, 3]", error)), Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(convert("gravity", "[1, 2]", error));
  EXPECT_EQ(std::get<std::vector<double>>(*convert("depths", "[0.1, 0.2]", error)).size(), 2u);
  EXPECT_FALSE(convert("depths", "[0.1, x]", error));
}

TEST(Params, RangesAreInclusiveOrExclusiveAsDeclared) {
  const ParamDecl decl = exampleDecl();
  const ParamSpec& restitution = *decl.find("restitution");
  EXPECT_EQ(restitution.rangeViolation(1.0), "");
  EXPECT_NE(restitution.rangeViolation(0.0), "") << "exclusive lower bound";
  EXPECT_NE(restitution.rangeViolation(1.0000001), "");
  EXPECT_NE(restitution.rangeViolation(std::nan("")), "");
  EXPECT_NE(decl.find("layers")->rangeViolation(std::int64_t{0}), "");
  EXPECT_NE(decl.find("depths")->rangeViolation(std::vector<double>{0.1, -0.1}), "") << "each element";
  EXPECT_NE(decl.find("buoyancy")->rangeViolation(std::string("partial")), "");
  EXPECT_EQ(decl.find("buoyancy")->rangeViolation(std::string("full")), "");
}

TEST(Params, ParamSetReadsTypedValues) {
  ParamSet set;
  set.set("x", 2.5);
  set.set("n", std::int64_t{4});
  EXPECT_EQ(set.getDouble("x"), 2.5);
  EXPECT_EQ(set.getInt("n"), 4);
  EXPECT_THROW(set.getInt("x"), std::logic_error);
  EXPECT_THROW(set.getDouble("missing"), std::logic_error);
}

TEST(Diagnostics, SuggestsTheClosestName) {
  EXPECT_EQ(closestMatch("restitutoin", {"restitution", "friction"}), "restitution");
  EXPECT_EQ(closestMatch("zzzzzz", {"restitution", "friction"}), "");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  Diagnostics diagnostics;
  diagnostics.add({"a.yaml", 3, 7}, "components.x", "bad");
  EXPECT_EQ(diagnostics.format(), "a.yaml:3:7: components.x: bad");
}

}  // namespace
}  // namespace bedload
