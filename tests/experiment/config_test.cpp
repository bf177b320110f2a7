// Experiment files: every kind of bad input gives its exact one-line message.
#include "experiment/config.h"
#include "experiment/trial.h"

#include <gtest/gtest.h>

#include <fstream>

using namespace categorize::experiment;
namespace fs = std::filesystem;

namespace {

// Writes files into a fresh temporary folder; paths in messages are relative to it.
class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("categorize-config-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    old_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  static void write(const std::string& name, const std::string& text) {
    fs::create_directories(fs::path(name).parent_path().empty() ? "." : fs::path(name).parent_path());
    std::ofstream(name) << text;
  }
  // The problems of loading `name`, one formatted line each.
  static std::vector<std::string> problems(const std::string& name, std::vector<std::string> sets = {}) {
    try {
      load_experiment(fs::path(name), sets);
    } catch (const BadInput& e) {
      std::vector<std::string> lines;
      for (const auto& p : e.problems()) lines.push_back(p.format());
      return lines;
    }
    return {};
  }
  fs::path dir_, old_;
};

using Lines = std::vector<std::string>;

}  // namespace

TEST_F(Files, AGoodFileLoads) {
  write("x.toml", R"([experiment]
trials = 3
[model]
beta = 0.6
)");
  const auto e = load_experiment(fs::path("x.toml"));
  EXPECT_EQ(e.run.trials, 3);
  EXPECT_EQ(e.reentrant.beta, 0.6);
  EXPECT_EQ(e.run.name, "x");
  EXPECT_EQ(e.run.output, "out/x");
  ASSERT_EQ(e.objects.size(), 2u);
  EXPECT_EQ(e.objects[0].name, "conductive");
}

TEST_F(Files, SyntaxError) {
  write("x.toml", "[experiment]\ntrials = = 3\n");
  const auto p = problems("x.toml");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].rfind("x.toml:2:", 0), 0u) << p[0];
  EXPECT_NE(p[0].find(": syntax: "), std::string::npos) << p[0];
}

TEST_F(Files, UnknownKeySuggestsTheClosest) {
  write("x.toml", "[model]\nbta = 0.5\n");
  EXPECT_EQ(problems("x.toml"), Lines{"x.toml:2:1: model.bta: unknown key (did you mean model.beta?)"});
}

TEST_F(Files, UnknownKeyWithNoNearOnePointsToTheReference) {
  write("x.toml", "[model]\nno_such_thing = 1\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml:2:1: model.no_such_thing: unknown key (every key: categorize validate --reference)"});
}

TEST_F(Files, WrongTypes) {
  write("x.toml", "[experiment]\ntrials = 4.5\nseed = \"ten\"\n");
  EXPECT_EQ(problems("x.toml"),
            (Lines{"x.toml:2:1: experiment.trials: must be an integer, not 4.5 (allowed: an integer [1, 100000])",
                   "x.toml:3:1: experiment.seed: must be an integer, not \"ten\" (allowed: an integer [0, 9007199254740991])"}));
}

TEST_F(Files, OutOfRangeValues) {
  write("x.toml", "[model]\nalpha = 1.0\nbeta = 0\neta = -0.1\nepsilon = -1\n");
  const auto p = problems("x.toml");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "x.toml:2:1: model.alpha: 1.0 is out of range (allowed: a number (0, 1))");
  EXPECT_EQ(p[1], "x.toml:3:1: model.beta: 0 is out of range (allowed: a number (0, 1))");
  EXPECT_EQ(p[2].rfind("x.toml:4:1: model.eta: -0.1 is out of range (allowed: a number >= 0", 0), 0u) << p[2];
  EXPECT_EQ(p[3].rfind("x.toml:5:1: model.epsilon: -1 is out of range (allowed: a number >= 0", 0), 0u) << p[3];
}

TEST_F(Files, NegativeCountsAndSizes) {
  write("x.toml", "[objects.plain]\ncount = -2\ndiameter = -0.01\n");
  const auto p = problems("x.toml");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].rfind("x.toml:2:1: objects.plain.count: -2 is out of range", 0), 0u) << p[0];
  EXPECT_EQ(p[1].rfind("x.toml:3:1: objects.plain.diameter: -0.01 is out of range", 0), 0u) << p[1];
}

TEST_F(Files, MissingInclude) {
  write("x.toml", "include = [\"configs/nope.toml\"]\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml:1:12: include: cannot read \"configs/nope.toml\" (No such file or directory)"});
}

// the file's own problems are reported with the include's, but not relations between keys: the
// missing file may have set the other key
TEST_F(Files, AMissingIncludeDoesNotHideTheFilesOtherProblems) {
  write("x.toml", "include = \"nope.toml\"\n[model]\nbta = 0.6\nfocus_ref = 0.2\n[experiment]\ntrials = 4.5\n");
  EXPECT_EQ(problems("x.toml"),
            (Lines{"x.toml:1:11: include: cannot read \"nope.toml\" (No such file or directory)",
                   "x.toml:3:1: model.bta: unknown key (did you mean model.beta?)",
                   "x.toml:6:1: experiment.trials: must be an integer, not 4.5 (allowed: an integer [1, 100000])"}));
}

TEST_F(Files, ASyntaxErrorInAnIncludeDoesNotHideTheFilesOtherProblems) {
  write("base.toml", "[model\n");
  write("x.toml", "include = \"base.toml\"\n[model]\nbeta = 2\n");
  const auto p = problems("x.toml");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].rfind("base.toml:1:", 0), 0u) << p[0];
  EXPECT_EQ(p[1], "x.toml:3:1: model.beta: 2 is out of range (allowed: a number (0, 1))");
}

// a copy of an experiment file elsewhere: the message names the path as written and as resolved
TEST_F(Files, MissingIncludeRelativeToTheFilesFolder) {
  write("sub/x.toml", "include = [\"../configs/nope.toml\"]\n");
  EXPECT_EQ(problems("sub/x.toml"),
            Lines{"sub/x.toml:1:12: include: cannot read \"configs/nope.toml\" (\"../configs/nope.toml\" from this "
                  "file's folder; No such file or directory)"});
}

TEST_F(Files, CircularInclude) {
  write("a.toml", "include = \"b.toml\"\n");
  write("b.toml", "include = \"a.toml\"\n");
  EXPECT_EQ(problems("a.toml"), Lines{"b.toml:1:11: include: circular include of \"a.toml\""});
}

TEST_F(Files, UnreadableFile) {
  EXPECT_EQ(problems("missing.toml"), Lines{"missing.toml: cannot read the file (No such file or directory)"});
}

TEST_F(Files, LaterKeysOverrideEarlierOnesAndSetOverridesAll) {
  write("configs/base.toml", "[model]\nbeta = 0.3\nalpha = 0.2\n");
  write("x.toml", "include = [\"configs/base.toml\"]\n[model]\nbeta = 0.4\n");
  auto e = load_experiment(fs::path("x.toml"));
  EXPECT_EQ(e.reentrant.beta, 0.4);
  EXPECT_EQ(e.reentrant.alpha, 0.2);
  e = load_experiment(fs::path("x.toml"), {"model.beta=0.6"});
  EXPECT_EQ(e.reentrant.beta, 0.6);
}

TEST_F(Files, ProblemsInIncludedFilesNameThatFile) {
  write("configs/base.toml", "[model]\nbeta = 2\n");
  write("x.toml", "include = \"configs/base.toml\"\n[experiment]\ntrials = 0\n");
  EXPECT_EQ(problems("x.toml"),
            (Lines{"configs/base.toml:2:1: model.beta: 2 is out of range (allowed: a number (0, 1))",
                   "x.toml:3:1: experiment.trials: 0 is out of range (allowed: an integer [1, 100000])"}));
}

TEST_F(Files, BadSetOverride) {
  write("x.toml", "");
  EXPECT_EQ(problems("x.toml", {"model.beta=1.5"}),
            Lines{"--set #1: model.beta: 1.5 is out of range (allowed: a number (0, 1))"});
  EXPECT_EQ(problems("x.toml", {"nonsense"}),
            Lines{"--set #1: nonsense: expected KEY=VALUE, e.g. --set model.beta=0.6"});
}

// a key of the other model says which model it belongs to
TEST_F(Files, ModelKeysDependOnTheModel) {
  write("x.toml", "[experiment]\nmodel = \"smm\"\nstop_kind = \"small\"\n[model]\nalpha = 0.5\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml:5:1: model.alpha: not a key of model smm: it belongs to model reentrant (experiment.model)"});
  write("y.toml", "[model]\nsmm_q_gain = 3\n");
  EXPECT_EQ(problems("y.toml"),
            Lines{"y.toml:2:1: model.smm_q_gain: not a key of model reentrant: it belongs to model smm (experiment.model)"});
}

TEST_F(Files, UnknownModel) {
  write("x.toml", "[experiment]\nmodel = \"bayes\"\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml:2:1: experiment.model: \"bayes\" is not allowed (allowed: one of: reentrant, smm)"});
}

TEST_F(Files, StopKindMustBeAnObjectKind) {
  write("x.toml", "[experiment]\nstop_kind = \"plane\"\n");
  EXPECT_EQ(problems("x.toml"), Lines{"x.toml:2:1: experiment.stop_kind: \"plane\" is not an object kind "
                                      "(allowed: one of: conductive, plain)"});
}

TEST_F(Files, ANewObjectKindStartsFromDefaultsAndAKnownOneFromItsModelDefault) {
  write("x.toml", "[objects.plain]\ncount = 7\n[objects.conductive]\ncount = 3\n");
  const auto e = load_experiment(fs::path("x.toml"));
  ASSERT_EQ(e.objects.size(), 2u);
  EXPECT_EQ(e.objects[1].name, "plain");
  EXPECT_EQ(e.objects[1].count, 7);
  EXPECT_EQ(e.objects[1].surface, categorize::world::default_objects_h()[1].surface);
  EXPECT_TRUE(e.objects[0].conductive);
}

TEST_F(Files, SetChangesOrAddsAKindWhileTheFileDefinesTheSet) {
  // no [objects] in the file (or no file): the model's kinds, changed or extended by --set
  const auto builtin = load_experiment(std::nullopt, {"objects.plain.count=10", "objects.blue.count=3"});
  ASSERT_EQ(builtin.objects.size(), 3u);
  EXPECT_EQ(builtin.objects[0].name, "conductive");
  EXPECT_EQ(builtin.objects[0].count, 20);
  EXPECT_EQ(builtin.objects[1].name, "plain");
  EXPECT_EQ(builtin.objects[1].count, 10);
  EXPECT_EQ(builtin.objects[2].name, "blue");
  // a file's [objects.NAME] tables are its whole set
  write("x.toml", "[objects.plain]\ncount = 7\n");
  const auto file = load_experiment(fs::path("x.toml"), {"objects.plain.count=8"});
  ASSERT_EQ(file.objects.size(), 1u);
  EXPECT_EQ(file.objects[0].count, 8);
}

TEST_F(Files, AnArenaTooCrowdedForRandomPlacementIsRefused) {
  write("x.toml", "[objects.plain]\ncount = 200\n[objects.conductive]\ncount = 200\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml: objects: 400 objects with their arena.min_spacing cover 107.6 % of the free floor (at "
                  "most 45 % can be placed at random): lower objects.*.count or arena.min_spacing, or raise "
                  "arena.size"});
}

TEST_F(Files, ResolvedTomlLoadsBackToTheSameConfiguration) {
  write("x.toml", "[model]\nbeta = 0.55\n[experiment]\ntrials = 2\n");
  const auto e = load_experiment(fs::path("x.toml"));
  write("y.toml", resolved_toml(e));
  const auto again = load_experiment(fs::path("y.toml"));
  EXPECT_EQ(resolved_toml(again).substr(resolved_toml(again).find('\n')),
            resolved_toml(e).substr(resolved_toml(e).find('\n')));
}

TEST(BuiltIn, TheControllerTakesItsHorizonRowFromTheCamera) {
  EXPECT_EQ(controller_params(load_experiment(std::nullopt)).horizon_row, 25);
  EXPECT_EQ(controller_params(load_experiment(std::nullopt, {"camera.horizon_row=60"})).horizon_row, 60);
}

TEST(BuiltIn, TheBuiltInDefaultIsExperimentsDefaultToml) {
  const auto builtin = load_experiment(std::nullopt);
  const auto file = load_experiment(fs::path(SOURCE_DIR) / "experiments/default.toml");
  auto body = [](const Experiment& e) {
    const auto t = resolved_toml(e);
    return t.substr(t.find('\n'));
  };
  EXPECT_EQ(body(builtin), body(file));
}

TEST_F(Files, RelationsBetweenKeysAreChecked) {
  write("x.toml", "[physics]\ndt = 0.003\ncontrol_dt = 0.1\n");
  EXPECT_EQ(problems("x.toml"),
            Lines{"x.toml:3:1: physics.control_dt = 0.1 must be a whole multiple of physics.dt = 0.003"});
  write("y.toml", "[encounter]\nattend_distance = 0.2\nleave_distance = 0.1\n");
  EXPECT_EQ(problems("y.toml"),
            Lines{"y.toml:3:1: encounter.leave_distance: must be larger than encounter.attend_distance (0.2)"});
}
