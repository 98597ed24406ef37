// The case parser's errors, one test per kind: each names the file and line, the key, and what is
// allowed. Also: --set overrides, and a bad case makes `tpd run` exit with 2 and write nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run_command.hpp"
#include "io/case_error.hpp"
#include "io/case_file.hpp"
#include "io/frames_reader.hpp"

#include "case_text_support.hpp"

namespace tpd::test {
namespace {

TEST(CaseFile, BaseCaseParses) {
  const io::Case c = io::parse_case(base, "case.toml");
  EXPECT_EQ(c.particles.count, 20u);
  EXPECT_EQ(c.dimension, 2);
  EXPECT_EQ(c.walls.size(), 1u);
}

TEST(CaseFile, UnknownKeyNamesFileLineAndAllowedKeys) {
  const std::string e = error_of(replaced(base, "count = 20", "count = 20\ncolour = \"red\""));
  EXPECT_NE(e.find("case.toml:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("'particles.colour'"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("diameter"), std::string::npos) << e;  // lists what is allowed
}

TEST(CaseFile, WrongType) {
  const std::string e = error_of(replaced(base, "count = 20", "count = \"many\""));
  EXPECT_NE(e.find("case.toml:13:"), std::string::npos) << e;
  EXPECT_NE(e.find("'particles.count'"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
}

TEST(CaseFile, OutOfRange) {
  const std::string e = error_of(replaced(base, "restitution = 0.5", "restitution = 1.5"));
  EXPECT_NE(e.find("case.toml:9:"), std::string::npos) << e;
  EXPECT_NE(e.find("'contact.restitution'"), std::string::npos) << e;
  EXPECT_NE(e.find("(0, 1]"), std::string::npos) << e;
}

TEST(CaseFile, UnknownEffect) {
  const std::string e = error_of(replaced(base, "\"gravity\"]", "\"gravity\", \"magnetism\"]"));
  EXPECT_NE(e.find("case.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("magnetism"), std::string::npos) << e;
  EXPECT_NE(e.find("allowed: contact, friction, gravity, conduction, expansion"), std::string::npos) << e;
}

TEST(CaseFile, EffectDependency) {
  const std::string e = error_of(replaced(base, "[\"contact\", \"friction\", \"gravity\"]", "[\"friction\", \"gravity\"]"));
  EXPECT_NE(e.find("'effects'"), std::string::npos) << e;
  EXPECT_NE(e.find("needs effect 'contact'"), std::string::npos) << e;
}

TEST(CaseFile, SectionOfDisabledEffect) {
  const std::string e = error_of(replaced(base, ", \"gravity\"]", "]"));
  EXPECT_NE(e.find("case.toml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("'gravity'"), std::string::npos) << e;
  EXPECT_NE(e.find("does not enable"), std::string::npos) << e;
}

TEST(CaseFile, WallFrictionWithoutFrictionEffect) {
  std::string text = replaced(base, "\"friction\", ", "");
  text = replaced(text, "normal = [0.0, 1.0, 0.0]", "normal = [0.0, 1.0, 0.0]\nfriction = 0.2");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("'walls.0.friction'"), std::string::npos) << e;
  EXPECT_NE(e.find("effect 'friction'"), std::string::npos) << e;
}

TEST(CaseFile, MissingRequiredKey) {
  const std::string e = error_of(replaced(base, "diameter = 3.0e-3\n", ""));
  EXPECT_NE(e.find("case.toml:11:"), std::string::npos) << e;  // the table that lacks it
  EXPECT_NE(e.find("'particles.diameter'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(CaseFile, UnknownMaterial) {
  const std::string e = error_of(replaced(base, "material = \"steel\"", "material = \"cheese\""));
  EXPECT_NE(e.find("case.toml:12:"), std::string::npos) << e;
  EXPECT_NE(e.find("known: glass, steel"), std::string::npos) << e;
}

TEST(CaseFile, MixtureDrawsExactCountsAndBySizeGivesTheFines) {
  const std::string mixture = "materials = [\"steel\", \"glass\"]\nfractions = [0.75, 0.25]";
  io::Case c = io::parse_case(replaced(base, "material = \"steel\"", mixture), "case.toml");
  ASSERT_EQ(c.particles.materials, (std::vector<std::string>{"steel", "glass"}));
  io::InitialPacking p = io::initial_packing(c);
  EXPECT_EQ(std::count(p.material.begin(), p.material.end(), 1), 5);  // round(0.25 x 20)
  EXPECT_EQ(io::assign_materials(c.particles, p.radii), p.material);  // the same again
  c.particles.seed = 2;
  EXPECT_NE(io::assign_materials(c.particles, p.radii), p.material);  // another seed, another draw
  // by_size: the last material takes the smallest grains.
  const std::vector<double> radii = {3.0, 1.0, 4.0, 1.5, 5.0, 9.0, 2.0, 6.0};
  c.particles.assign = io::ParticleSpec::Assign::by_size;
  const std::vector<std::uint16_t> m = io::assign_materials(c.particles, radii);
  EXPECT_EQ(m, (std::vector<std::uint16_t>{0, 1, 0, 1, 0, 0, 0, 0}));  // round(0.25 x 8) = 2: radii 1.0 and 1.5
}

TEST(CaseFile, MixtureKeysAreChecked) {
  auto with = [&](const std::string& particles) { return error_of(replaced(base, "material = \"steel\"", particles)); };
  EXPECT_NE(with("material = \"steel\"\nmaterials = [\"steel\"]\nfractions = [1.0]").find("give either particles.material"),
            std::string::npos);
  EXPECT_NE(with("materials = [\"steel\", \"glass\"]\nfractions = [0.5]").find("one number fraction per material"),
            std::string::npos);
  EXPECT_NE(with("materials = [\"steel\", \"glass\"]\nfractions = [0.5, 0.6]").find("sum to 1"), std::string::npos);
  EXPECT_NE(with("materials = [\"steel\", \"cheese\"]\nfractions = [0.5, 0.5]").find("known: glass, steel"), std::string::npos);
  EXPECT_NE(with("materials = [\"steel\", \"steel\"]\nfractions = [0.5, 0.5]").find("listed twice"), std::string::npos);
  EXPECT_NE(with("material = \"steel\"\nassign = \"by_size\"").find("only with particles.materials"), std::string::npos);
  EXPECT_NE(with("materials = [\"steel\", \"glass\"]\nfractions = [0.5, 0.5]\nassign = \"alphabetical\"").find("by_size"),
            std::string::npos);
}

TEST(CaseFile, MixtureTimeStepIsTheSmallestOverItsMaterials) {
  // Glass is softer and lighter than steel: sqrt(rho / G) is 0.98 of steel's, so glass sets the step.
  const std::string mixture = "materials = [\"steel\", \"glass\"]\nfractions = [0.5, 0.5]";
  const io::Case mixed = io::parse_case(replaced(base, "material = \"steel\"", mixture), "case.toml");
  const io::Case steel = io::parse_case(base, "case.toml");
  const io::Case glass = io::parse_case(replaced(base, "material = \"steel\"", "material = \"glass\""), "case.toml");
  const double dt_mixed = io::mechanics_time_step(mixed, io::initial_packing(mixed));
  const double dt_glass = io::mechanics_time_step(glass, io::initial_packing(glass));
  EXPECT_DOUBLE_EQ(dt_mixed, std::min(dt_glass, io::mechanics_time_step(steel, io::initial_packing(steel))));
}

TEST(CaseFile, TimeStepSetDirectlyIsCheckedAgainstTheRayleighTime) {
  // Steel, d = 3 mm: the Rayleigh time is about 1.6e-6 s, so 1e-7 s is allowed and 1e-6 s is not (> half).
  const io::Case c = io::parse_case(replaced(base, "restitution = 0.5", "restitution = 0.5\ntime_step = 1e-7"), "case.toml");
  ASSERT_TRUE(c.time_step.has_value());
  EXPECT_DOUBLE_EQ(io::mechanics_time_step(c, io::initial_packing(c)), 1e-7);
  const std::string too_big = error_of(replaced(base, "restitution = 0.5", "restitution = 0.5\ntime_step = 1e-6"));
  EXPECT_NE(too_big.find("case.toml:10"), std::string::npos) << too_big;
  EXPECT_NE(too_big.find("contact.time_step"), std::string::npos) << too_big;
  EXPECT_NE(too_big.find("half the smallest grain's Rayleigh time"), std::string::npos) << too_big;
  const std::string both =
      error_of(replaced(base, "restitution = 0.5", "restitution = 0.5\ntime_step = 1e-7\ntime_step_fraction = 0.1"));
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
}

TEST(CaseFile, InvalidToml) {
  const std::string e = error_of(replaced(base, "count = 20", "count = = 20"));
  EXPECT_NE(e.find("case.toml:13:"), std::string::npos) << e;
  EXPECT_NE(e.find("not valid TOML"), std::string::npos) << e;
}

TEST(CaseFile, NotEnoughLatticeSites) {
  const std::string e = error_of(replaced(base, "count = 20", "count = 5000"));
  EXPECT_NE(e.find("'particles.count'"), std::string::npos) << e;
  EXPECT_NE(e.find("lattice sites fit"), std::string::npos) << e;
}

TEST(CaseFile, OverlappingLattice) {
  const std::string e = error_of(replaced(base, "spacing = 3.2e-3", "spacing = 2.0e-3"));
  EXPECT_NE(e.find("'particles.lattice.spacing'"), std::string::npos) << e;
  EXPECT_NE(e.find("overlap"), std::string::npos) << e;
}

TEST(CaseFile, StageChangesUnknownWall) {
  const std::string e = error_of(base + "[[stages.walls]]\nwall = \"lid\"\nmotion = \"load\"\nload = 5.0\n");
  EXPECT_NE(e.find("'stages.0.walls.0.wall'"), std::string::npos) << e;
  EXPECT_NE(e.find("no plane wall"), std::string::npos) << e;
}

TEST(CaseFile, SetOverridesAnyKey) {
  const io::Case c = io::parse_case(base, "case.toml",
                                    {"particles.count=10", "stages.0.duration=0.5", "name=renamed",
                                     "contact.time_step_fraction=0.1"});
  EXPECT_EQ(c.particles.count, 10u);
  EXPECT_DOUBLE_EQ(c.stages[0].duration, 0.5);
  EXPECT_EQ(c.name, "renamed");
  EXPECT_DOUBLE_EQ(c.time_step_fraction, 0.1);
}

TEST(CaseFile, BadSetValueNamesTheOption) {
  std::string e = error_of(base, {"contact.restitution=2"});
  EXPECT_NE(e.find("--set contact.restitution"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of(base, {"stages.3.duration=1"});
  EXPECT_NE(e.find("past the end"), std::string::npos) << e;
  e = error_of(base, {"contact.restitutoin=0.3"});
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("--set contact.restitutoin"), std::string::npos) << e;
  e = error_of(base, {"novalue"});
  EXPECT_NE(e.find("KEY.PATH=VALUE"), std::string::npos) << e;
}

const std::string conduction_section = R"(
[conduction]
initial_temperature = 300.0

[conduction.walls.bottom]
temperature = 300.0
steps = [[0.0, 400.0]]
)";

std::string with_conduction() {
  return replaced(base, "\"gravity\"]", "\"gravity\", \"conduction\"]") + conduction_section;
}

TEST(CaseFile, ConductionSectionParses) {
  const io::Case c = io::parse_case(with_conduction(), "case.toml");
  ASSERT_TRUE(c.conduction.has_value());
  ASSERT_EQ(c.conduction->walls.size(), 1u);
  EXPECT_DOUBLE_EQ(c.conduction->walls[0].at(-1.0), 300.0);
  EXPECT_DOUBLE_EQ(c.conduction->walls[0].at(0.0), 400.0);
}

TEST(CaseFile, ConductionSectionWithoutTheEffect) {
  const std::string e = error_of(base + conduction_section);
  EXPECT_NE(e.find("'conduction'"), std::string::npos) << e;
  EXPECT_NE(e.find("does not enable"), std::string::npos) << e;
}

TEST(CaseFile, HeatStageNeedsConduction) {
  const std::string e = error_of(replaced(base, "type = \"run\"", "type = \"heat\""));
  EXPECT_NE(e.find("'stages.0.type'"), std::string::npos) << e;
  EXPECT_NE(e.find("needs effect 'conduction'"), std::string::npos) << e;
}

TEST(CaseFile, ConductionWallMustExist) {
  const std::string e = error_of(replaced(with_conduction(), "[conduction.walls.bottom]", "[conduction.walls.floor]"));
  EXPECT_NE(e.find("'conduction.walls.floor'"), std::string::npos) << e;
  EXPECT_NE(e.find("no wall is named"), std::string::npos) << e;
}

TEST(CaseFile, TemperatureStepsMustIncrease) {
  const std::string e = error_of(replaced(with_conduction(), "steps = [[0.0, 400.0]]", "steps = [[5.0, 400.0], [1.0, 300.0]]"));
  EXPECT_NE(e.find("'conduction.walls.bottom.steps'"), std::string::npos) << e;
  EXPECT_NE(e.find("must increase"), std::string::npos) << e;
}

TEST(CaseFile, LinearSolverOnlyWithCvode) {
  const std::string e = error_of(replaced(with_conduction(), "initial_temperature = 300.0",
                                          "initial_temperature = 300.0\nintegrator = \"euler\"\nlinear_solver = \"klu\""));
  EXPECT_NE(e.find("'conduction.linear_solver'"), std::string::npos) << e;
}

TEST(CaseFile, BadCaseExitsWithTwoAndWritesNothing) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tpd_bad_case_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "bad.toml";
  {
    std::ofstream out(file);
    out << replaced(base, "restitution = 0.5", "restitution = -1");
  }
  app::RunOptions options;
  options.case_file = file.string();
  options.out_dir = (dir / "out").string();
  options.quiet = true;
  EXPECT_EQ(app::run_case(options), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  EXPECT_EQ(app::check_case(options), 2);
  options.case_file = (dir / "missing.toml").string();
  EXPECT_EQ(app::run_case(options), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tpd::test
