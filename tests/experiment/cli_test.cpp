// The real binary: help, version, and every kind of bad input exits 2 with its one-line
// message and leaves the output folder untouched.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout and stderr together
};

Result run(const std::string& args) {
  Result r;
  const std::string cmd = fmt::format("{} {} 2>&1", CATEGORIZE_BIN, args);
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("categorize-cli-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
    std::ofstream(dir_ / "out" / "keep.txt") << "precious\n";
    old_ = fs::current_path();
    fs::current_path(dir_);
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(dir_);
  }
  // the output folder holds exactly what it held before
  void expect_untouched() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "out")) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"keep.txt"});
    std::ifstream in(dir_ / "out" / "keep.txt");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "precious");
  }
  void expect_bad(const std::string& toml, const std::string& message, const std::string& extra = "") {
    std::ofstream("x.toml") << toml;
    const auto r = run("run x.toml --out out " + extra);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.out, message + "\n");
    expect_untouched();
  }
  fs::path dir_, old_;
};

}  // namespace

TEST_F(Cli, HelpListsTheSubcommands) {
  const auto r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("run"), std::string::npos);
  EXPECT_NE(r.out.find("validate"), std::string::npos);
  EXPECT_NE(r.out.find("snapshot"), std::string::npos);
  EXPECT_NE(r.out.find("tune"), std::string::npos);
  EXPECT_NE(r.out.find("merge"), std::string::npos);
  EXPECT_NE(r.out.find("report"), std::string::npos);
  EXPECT_NE(r.out.find("`categorize SUBCOMMAND --help` shows a subcommand's options."), std::string::npos);
  EXPECT_EQ(run("run --help").out.find("SUBCOMMAND --help"), std::string::npos);  // only on the top level
  EXPECT_EQ(run("run --help").code, 0);
  EXPECT_EQ(run("validate --help").code, 0);
}

TEST_F(Cli, VersionNamesTheRevision) {
  const auto r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("categorize 0.1.0 (", 0), 0u) << r.out;
}

TEST_F(Cli, NoSubcommandIsBadInput) { EXPECT_EQ(run("").code, 2); }

TEST_F(Cli, AnUnknownSubcommandIsNamed) {
  const auto r = run("bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "categorize: unknown subcommand 'bogus' (one of: run, merge, validate, tune, report, snapshot; "
                   "see --help)\n");
}

TEST_F(Cli, SeedOptionIsCheckedLikeTheKey) {
  for (const char* sub : {"run", "tune"}) {
    const auto r = run(fmt::format("{} --seed 9007199254740992 --out out", sub));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(r.out.rfind("--seed: experiment.seed: 9007199254740992 is out of range (allowed: an integer [0, "
                          "9007199254740991])\n", 0), 0u) << r.out;
  }
  EXPECT_EQ(run("run --seed 18446744073709551616 --out out").code, 2);
  const auto word = run("run --seed abc --out out");
  EXPECT_EQ(word.code, 2);
  EXPECT_EQ(word.out.rfind("--seed: experiment.seed: must be an integer, not \"abc\" (allowed: an integer [0, "
                           "9007199254740991])\n", 0), 0u) << word.out;
  expect_untouched();
}

TEST_F(Cli, SnapshotIntoAFileIsBadInput) {
  std::ofstream("blocker") << "a file\n";
  const auto r = run("snapshot --out blocker");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out, "blocker: cannot create the snapshot folder (a file of that name exists)\n");
}

// --eye points the fovea during the scripted steps; a point that puts the fovea off the image, or
// no step to move the eye in, is bad input and writes nothing
TEST_F(Cli, SnapshotEyeIsWhereTheFoveaIs) {
  const auto r = run("snapshot --steps 2 --eye 137,57 --out out/snap");
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in("out/snap/sensors.csv");
  std::stringstream csv;
  csv << in.rdbuf();
  EXPECT_NE(csv.str().find("\neye_x,137\neye_y,57\n"), std::string::npos) << csv.str();
  fs::remove_all("out/snap");
  auto bad = run("snapshot --steps 2 --eye 151,57 --out out/snap");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out.rfind("--eye: \"151,57\" is not X,Y with X in [10, 150] and Y in [10, 110] (camera pixels, the "
                          "fovea inside the image)\n", 0), 0u) << bad.out;
  bad = run("snapshot --eye 80,60 --out out/snap");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out, "--eye: needs --steps 1 or more: the eye moves to a commanded point in a step\n");
  expect_untouched();
}

TEST_F(Cli, BadOptionIsBadInput) {
  const auto r = run("run --trials 0 --out out");
  EXPECT_EQ(r.code, 2) << r.out;
  expect_untouched();
}

TEST_F(Cli, SyntaxError) {
  std::ofstream("x.toml") << "[experiment\n";
  const auto r = run("run x.toml --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out.rfind("x.toml:1:", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(": syntax: "), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  expect_untouched();
}

TEST_F(Cli, UnknownKey) {
  expect_bad("[model]\nbta = 0.6\n", "x.toml:2:1: model.bta: unknown key (did you mean model.beta?)");
}

TEST_F(Cli, NotAnInteger) {
  expect_bad("[experiment]\ntrials = 4.5\n",
             "x.toml:2:1: experiment.trials: must be an integer, not 4.5 (allowed: an integer [1, 100000])");
}

TEST_F(Cli, AWordForANumber) {
  expect_bad("[experiment]\ntrials = \"ten\"\n",
             "x.toml:2:1: experiment.trials: must be an integer, not \"ten\" (allowed: an integer [1, 100000])");
}

TEST_F(Cli, OutOfRange) {
  expect_bad("[model]\nbeta = 1.3\n", "x.toml:2:1: model.beta: 1.3 is out of range (allowed: a number (0, 1))");
}

TEST_F(Cli, AllProblemsOfAFileTogether) {
  expect_bad("[model]\nbeta = 1.3\nalpha = 0\n",
             "x.toml:2:1: model.beta: 1.3 is out of range (allowed: a number (0, 1))\n"
             "x.toml:3:1: model.alpha: 0 is out of range (allowed: a number (0, 1))");
}

TEST_F(Cli, MissingInclude) {
  expect_bad("include = [\"nope.toml\"]\n",
             "x.toml:1:12: include: cannot read \"nope.toml\" (No such file or directory)");
}

TEST_F(Cli, CircularInclude) {
  std::ofstream("y.toml") << "include = \"x.toml\"\n";
  expect_bad("include = \"y.toml\"\n", "y.toml:1:11: include: circular include of \"x.toml\"");
}

TEST_F(Cli, UnreadableFile) {
  const auto r = run("run missing.toml --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "missing.toml: cannot read the file (No such file or directory)\n");
  expect_untouched();
}

TEST_F(Cli, BadSet) {
  expect_bad("", "--set #1: model.beta: 1.3 is out of range (allowed: a number (0, 1))", "--set model.beta=1.3");
}

// a relation between two keys is reported where the user set one of them, with both values
TEST_F(Cli, ARelationBetweenKeysPointsAtTheKeySet) {
  expect_bad("[experiment]\ntrials = 2\n[model]\nfocus_ref = 0.2\n",
             "x.toml:4:1: model.focus_ref (0.2) must be above model.focus_floor (0.4)");
  expect_bad("", "--set #1: model.focus_ref (0.7) must be above model.focus_floor (0.8)",
             "--set model.focus_floor=0.8");
}

TEST_F(Cli, ValidatePrintsTheResolvedConfiguration) {
  std::ofstream("x.toml") << "[model]\nbeta = 0.6\n";
  const auto r = run("validate x.toml");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("\n[model]\n"), std::string::npos);
  EXPECT_NE(r.out.find("\nbeta = 0.6  #"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("units"), std::string::npos);
  EXPECT_EQ(run("validate x.toml --set model.beta=3").code, 2);
  // repeated --set before or after the file
  const auto s = run("validate --set model.beta=0.7 --set model.alpha=0.2 x.toml");
  EXPECT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("\nbeta = 0.7  #"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("\nalpha = 0.2  #"), std::string::npos) << s.out;
}

TEST_F(Cli, ValidateOfTheShippedExperiments) {
  for (const char* name : {"default", "conductive-objects", "graspable-pegs"}) {
    const auto r = run(fmt::format("validate {}/experiments/{}.toml", SOURCE_DIR, name));
    EXPECT_EQ(r.code, 0) << name << ": " << r.out;
  }
}

TEST_F(Cli, AnUnwritableOutputFolderIsReportedBeforeAnyTrial) {
  std::ofstream("x.toml") << "";
  std::ofstream("blocker") << "a file, not a folder\n";
  const auto r = run("run x.toml --out blocker/run");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(r.out.rfind("blocker/run: cannot create the run folder (", 0), 0u) << r.out;
  expect_untouched();
}

TEST_F(Cli, ABadShardIsBadInput) {
  std::ofstream("x.toml") << "";
  const auto r = run("run x.toml --shard 3/3 --out out");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "--shard: \"3/3\" is not K/N with 0 <= K < N (e.g. --shard 0/4)\n");
  expect_untouched();
}

TEST_F(Cli, ReportOfAnIncompleteRunFolderNamesTheMissingFile) {
  fs::create_directories("half");
  std::ofstream("half/config.toml") << "";
  const auto r = run("report half");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "half/manifest.json: missing: half is not a finished run folder (run `categorize run` to "
                   "completion first)\n");
}

TEST_F(Cli, AllTrialsFailedGivesNoDataAndTheReportSaysSo) {
  // 50 steps: every trial stops at the step cap before its protocol is done
  const auto r = run("run --set experiment.model=smm --set experiment.max_steps=50 --trials 2 --jobs 1 -q --out s");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("  no trial finished its protocol: no Table 1\n"), std::string::npos) << r.out;
  std::ifstream table("s/table1.csv");
  std::stringstream t;
  t << table.rdbuf();
  EXPECT_EQ(t.str(), "measure,peg,phase,mean,sd\n");
  const auto rep = run("report s");
  EXPECT_EQ(rep.code, 0) << rep.out;
  EXPECT_NE(rep.out.find("  2 of 2 trials failed (trials.csv)\n"), std::string::npos) << rep.out;
  EXPECT_NE(rep.out.find("no data (n=0)"), std::string::npos) << rep.out;
  std::ifstream md("s/report/report.md");
  std::stringstream m;
  m << md.rdbuf();
  EXPECT_NE(m.str().find("**2 of 2 trials failed**"), std::string::npos);
  EXPECT_NE(m.str().find("| no data "), std::string::npos);
}
