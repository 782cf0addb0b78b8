// What every writing command does with an existing output path (docs/OUTPUTS.md): foreign
// files survive, protected and foreign paths are refused with exit 2 and change nothing,
// scene names are labels, re-runs replace only vtolsim's files, a signal or a full or
// read-only file system leaves the previous outputs and no temporaries.
#include <gtest/gtest.h>

#include "helpers.h"
#include "process_helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;
using testing_support::Tree;
using testing_support::TreeChanges;

std::string Scene(const std::string& name) {
  return (DataDir() / "scenes" / name).string();
}
const std::string kQuickRun = " --no-plots --log-every 1000";

// `vtolsim ARGS` run in `dir`, with HOME set to `home` when given.
CommandResult RunIn(const fs::path& dir, const std::string& args, const fs::path& home = {}) {
  std::string prefix = "cd '" + dir.string() + "' && ";
  if (!home.empty()) prefix += "HOME='" + home.string() + "' ";
  return RunVtolsim(args, prefix);
}

// The nominal run, thinned, into `out` under `dir`; its exit code.
int QuickRun(const fs::path& dir, const std::string& out) {
  return RunIn(dir, "run " + Scene("run10-nominal.toml") + kQuickRun + " --out " + out).exit_code;
}

// The commands that take an output directory, with DIR to be replaced.
std::vector<std::string> DirectoryCommands() {
  return {"run " + Scene("run10-nominal.toml") + kQuickRun + " --out DIR",
          "compare " + Scene("run10-nominal.toml") + " --no-plots --out DIR", "table4 --plots DIR",
          "plot --tables --out DIR", "linearize --no-plots --out DIR"};
}

std::string With(std::string command, const std::string& dir) {
  return command.replace(command.find("DIR"), 3, "'" + dir + "'");
}

TEST(CliOutputs, RunKeepsForeignFilesAndReplacesOnlyItsOwn) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run11";
  ASSERT_EQ(RunIn(tmp.path(), "run " + Scene("run11-high50.toml") + " --out run11").exit_code, 0);
  EXPECT_TRUE(fs::exists(run / "altitude.png"));
  WriteFile(run / "notes.txt", "my notes");
  WriteFile(run / "rendered.mp4", "someone's video");
  const std::string old_log = ReadFile(run / "log.csv");
  const auto r =
      RunIn(tmp.path(), "run " + Scene("run11-high50.toml") + kQuickRun + " --out run11");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(run / "notes.txt"), "my notes");
  EXPECT_EQ(ReadFile(run / "rendered.mp4"), "someone's video");
  EXPECT_LT(ReadFile(run / "log.csv").size(), old_log.size());  // replaced (thinned)
  EXPECT_FALSE(fs::exists(run / "altitude.png"));               // the old run's plots went with it
  EXPECT_TRUE(testing_support::Temporaries(tmp.path()).empty());
}

TEST(CliOutputs, ProtectedForeignAndFilePathsAreRefusedAndChangeNothing) {
  TempDir tmp;
  const fs::path work = tmp.path() / "work";
  fs::create_directories(work / "foreign");
  fs::create_directories(tmp.path() / "home");
  WriteFile(work / "keep.txt", "keep");
  WriteFile(work / "foreign/precious.txt", "precious");
  WriteFile(work / "a-file", "a file");
  WriteFile(tmp.path() / "home/.profile", "home");
  const auto before = Tree(tmp.path());
  for (const std::string& command : DirectoryCommands()) {
    for (const std::string& dir :
         {std::string("."), std::string(".."), (tmp.path() / "home").string(), std::string("/"),
          std::string("a-file"), std::string("foreign")}) {
      const auto r = RunIn(work, With(command, dir), tmp.path() / "home");
      EXPECT_EQ(r.exit_code, 2) << command << " / " << dir << "\n" << r.output;
      EXPECT_NE(r.output.find("vtolsim: error:"), std::string::npos) << r.output;
      if (dir == "foreign") {
        EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
      }
    }
    // Even with --force, a protected directory stays refused.
    EXPECT_EQ(RunIn(work, With(command, ".") + " --force", tmp.path() / "home").exit_code, 2);
  }
  EXPECT_EQ(TreeChanges(before, Tree(tmp.path())), "");
}

TEST(CliOutputs, ForceWritesIntoAForeignDirectoryAndDeletesNothing) {
  TempDir tmp;
  fs::create_directories(tmp.path() / "mine");
  WriteFile(tmp.path() / "mine/precious.txt", "keep");
  WriteFile(tmp.path() / "mine/log.csv", "their log");
  const auto r =
      RunIn(tmp.path(), "run " + Scene("run10-nominal.toml") + kQuickRun + " --out mine --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadFile(tmp.path() / "mine/precious.txt"), "keep");
  EXPECT_NE(ReadFile(tmp.path() / "mine/log.csv"), "their log");
}

TEST(CliOutputs, FileOutputsRefuseAForeignFileOrADirectoryAndReplaceTheirOwn) {
  TempDir tmp;
  WriteFile(tmp.path() / "theirs.json", "theirs");
  fs::create_directory(tmp.path() / "adir");
  const auto before = Tree(tmp.path());
  for (const std::string& command :
       {std::string("table4 --json FILE"), std::string("gains --json FILE"),
        std::string("trim --kts 40 --fpm 0 --json FILE"), std::string("linearize --json FILE")}) {
    for (const char* file : {"theirs.json", "adir", "no/such/dir.json"}) {
      const auto r = RunIn(tmp.path(), With(command.substr(0, command.size() - 4) + "DIR", file));
      EXPECT_EQ(r.exit_code, 2) << command << " " << file << "\n" << r.output;
    }
  }
  EXPECT_EQ(TreeChanges(before, Tree(tmp.path())), "");
  for (int i = 0; i < 2; ++i) {  // written, then replaced
    const auto r = RunIn(tmp.path(), "gains --json g.json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(ReadFile(tmp.path() / "theirs.json"), "theirs");
}

TEST(CliOutputs, PlotIntoARunDirectoryRefusesAForeignFigure) {
  TempDir tmp;
  ASSERT_EQ(QuickRun(tmp.path(), "r"), 0);
  WriteFile(tmp.path() / "r/altitude.png", "my own drawing");
  const auto before = Tree(tmp.path());
  const auto r = RunIn(tmp.path(), "plot r");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("altitude.png"), std::string::npos) << r.output;
  EXPECT_EQ(TreeChanges(before, Tree(tmp.path())), "");
  ASSERT_EQ(RunIn(tmp.path(), "plot r --force").exit_code, 0);
  EXPECT_NE(ReadFile(tmp.path() / "r/altitude.png"), "my own drawing");
  EXPECT_EQ(RunIn(tmp.path(), "plot r").exit_code, 0);  // now vtolsim's: redrawn
}

TEST(CliOutputs, PathLikeSceneNamesAreRefusedWithoutAnOutDirectory) {
  TempDir tmp;
  std::string body = ReadFile(Scene("run10-nominal.toml"));
  body = body.substr(body.find('\n', body.find("name")) + 1);  // drop its own name line
  for (const char* name : {"..", "", "../../x", "/../..", "a/b", ".", "-rf"}) {
    WriteFile(tmp.path() / "scene.toml", "name = \"" + std::string(name) + "\"\n" + body);
    for (const char* command : {"run scene.toml --no-plots", "compare scene.toml --no-plots"}) {
      const auto r = RunIn(tmp.path(), command);
      EXPECT_EQ(r.exit_code, 2) << command << " name=" << name << "\n" << r.output;
      EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    }
  }
  EXPECT_EQ(testing_support::Tree(tmp.path()).size(), 1u);  // scene.toml, nothing else
  // The same scene with --out, and an ordinary label, both run.
  EXPECT_EQ(RunIn(tmp.path(), "run scene.toml --no-plots --log-every 1000 --out r").exit_code, 0);
  WriteFile(tmp.path() / "scene.toml", "name = \"Run 10 (nominal)\"\n" + body);
  EXPECT_EQ(RunIn(tmp.path(), "run scene.toml --no-plots --log-every 1000").exit_code, 0);
  EXPECT_TRUE(fs::exists(tmp.path() / "runs/Run 10 (nominal)/log.csv"));
}

TEST(CliOutputs, OutputsAreCheckedBeforeTheRun) {
  TempDir tmp;
  const auto r = RunIn(tmp.path(), "run " + Scene("run10-nominal.toml") +
                                       " --no-plots --out r --video /nonexistent/v.mp4");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.find("reached-stop"), std::string::npos) << "flew first:\n" << r.output;
  EXPECT_TRUE(fs::is_empty(tmp.path()));
}

// A run slow enough to be signalled mid-flight (about a second at dt = 0.2 ms).
const std::string kSlowRun = " --dt 2e-4 --no-plots --log-every 5000";

TEST(CliOutputs, SignalsMidRunLeaveThePreviousOutputsAndNoTemporaries) {
  TempDir tmp;
  ASSERT_EQ(QuickRun(tmp.path(), "r"), 0);
  WriteFile(tmp.path() / "r/notes.txt", "mine");
  const auto before = Tree(tmp.path());
  for (int sig : {SIGINT, SIGTERM, SIGKILL}) {
    const pid_t pid = testing_support::Start(VTOLSIM_EXE,
                                             {"run", Scene("run10-nominal.toml"), "--dt", "2e-4",
                                              "--no-plots", "--log-every", "5000", "--out", "r"},
                                             tmp.path());
    ASSERT_GT(pid, 0);
    // Beside r (its files can be swapped in whole), or inside it.
    const fs::path staging = tmp.path() / (".r.vtolsim-tmp-" + std::to_string(pid));
    ASSERT_TRUE(testing_support::WaitFor([&] { return fs::exists(staging); }, 10)) << sig;
    ::kill(pid, sig);
    const int status = testing_support::Wait(pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << sig;
    EXPECT_EQ(WTERMSIG(status), sig);
    if (sig != SIGKILL) {
      EXPECT_EQ(TreeChanges(before, Tree(tmp.path())), "") << "signal " << sig;
    } else {
      EXPECT_TRUE(fs::exists(staging));  // nobody could clean up: the next run here does
      EXPECT_EQ(RunIn(tmp.path(), "run " + Scene("run10-nominal.toml") + kQuickRun + " --out r")
                    .exit_code,
                0);
      EXPECT_TRUE(testing_support::Temporaries(tmp.path()).empty());
      EXPECT_EQ(ReadFile(tmp.path() / "r/notes.txt"), "mine");
    }
  }
}

TEST(CliOutputs, AUsersDirectoryInsideACompareDirectorySurvivesReruns) {
  TempDir tmp;
  const std::string compare = "compare " + Scene("run10-nominal.toml") + " --no-plots --out X";
  ASSERT_EQ(RunIn(tmp.path(), compare).exit_code, 0);
  fs::create_directory(tmp.path() / "X/rigid/notes");
  WriteFile(tmp.path() / "X/rigid/notes/n.txt", "mine");
  fs::create_directory(tmp.path() / "X/rigid/empty");
  for (int i = 0; i < 2; ++i) ASSERT_EQ(RunIn(tmp.path(), compare).exit_code, 0);
  EXPECT_EQ(ReadFile(tmp.path() / "X/rigid/notes/n.txt"), "mine");
  EXPECT_TRUE(fs::is_directory(tmp.path() / "X/rigid/empty"));
  EXPECT_EQ(testing_support::Tree(tmp.path()).count(".X.vtolsim-tmp"), 0u);
  EXPECT_TRUE(testing_support::Temporaries(tmp.path()).empty());
}

TEST(CliOutputs, OddButLegalRequestsGetClearAnswers) {
  TempDir tmp;
  ASSERT_EQ(QuickRun(tmp.path(), "r"), 0);
  const auto manifest = RunIn(tmp.path(), "gains --json r/.vtolsim-manifest.json");
  EXPECT_EQ(manifest.exit_code, 2) << manifest.output;
  EXPECT_NE(manifest.output.find("manifest"), std::string::npos) << manifest.output;
  const auto twice = RunIn(tmp.path(), "plot r r/ ./r");  // one directory, named three ways
  EXPECT_EQ(twice.exit_code, 0) << twice.output;
  EXPECT_TRUE(fs::exists(tmp.path() / "r/altitude.png"));
}

TEST(CliOutputs, AnIgnoredHangupStaysIgnored) {
  TempDir tmp;
  // As under nohup: SIGHUP ignored before vtolsim starts; vtolsim must fly on to the end.
  const pid_t pid =
      testing_support::Start("/bin/sh",
                             {"-c", "trap '' HUP; exec " + std::string(VTOLSIM_EXE) + " run " +
                                        Scene("run10-nominal.toml") + kSlowRun + " --out r"},
                             tmp.path());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(testing_support::WaitFor(
      [&] { return !testing_support::Temporaries(tmp.path()).empty(); }, 10));
  ::kill(pid, SIGHUP);
  const int status = testing_support::Wait(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(fs::exists(tmp.path() / "r/log.csv"));
}

// A 400 KB tmpfs (too small for a full log) holding a thinned run in r/; the test is
// skipped, saying why, where mounting is not allowed.
class CliOutputsOnTmpfs : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!tmpfs_.mounted()) GTEST_SKIP() << tmpfs_.why();
    ASSERT_EQ(QuickRun(root_, "r"), 0);
  }
  TempDir tmp_;
  const fs::path root_ = tmp_.path() / "small";
  testing_support::ScopedTmpfs tmpfs_{root_, "400k"};
};

TEST_F(CliOutputsOnTmpfs, AFullFileSystemIsExitOneWithThePreviousOutputsIntact) {
  const fs::path& fs_root = root_;
  const auto before = Tree(fs_root);
  for (const std::string& command :
       {"run " + Scene("run10-nominal.toml") + " --no-plots --out r",  // a 3.7 MB log
        "compare " + Scene("run10-nominal.toml") + " --no-plots --out c",
        // A vtolsim directory holds more than one output: compare's files beside the run's.
        "compare " + Scene("run10-nominal.toml") + " --no-plots --out r"}) {
    const auto r = RunIn(fs_root, command);
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(TreeChanges(before, Tree(fs_root)), "") << command;
  }
}

TEST_F(CliOutputsOnTmpfs, AReadOnlyFileSystemIsRefusedWithExitTwoAndChangesNothing) {
  const fs::path& root = root_;
  ASSERT_TRUE(tmpfs_.MakeReadOnly());
  const auto before = Tree(root);
  for (const std::string& command :
       {"run " + Scene("run10-nominal.toml") + kQuickRun + " --out r",
        "run " + Scene("run10-nominal.toml") + kQuickRun + " --out new",
        std::string("table4 --json t.json"), std::string("gains --json g.json"),
        std::string("plot --tables --out figs"), std::string("plot r")}) {
    const auto r = RunIn(root, command);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("Read-only file system"), std::string::npos) << r.output;
  }
  EXPECT_EQ(TreeChanges(before, Tree(root)), "");
}

}  // namespace
}  // namespace vtol::test
