// A key or a value of megabytes comes back in a message as a short excerpt (base/excerpt.h):
// from a scene file, a vehicle file, a sweep spec and the command line (issue 17: nine
// messages echoed more than 20 KB, one a 5 MB key).
#include <gtest/gtest.h>

#include <filesystem>

#include "base/excerpt.h"
#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

// "A few hundred bytes": the longest of these messages, ~600 bytes, is --by's, which lists
// every column it could name.
constexpr std::size_t kMaxMessageBytes = 700;

// A key of a megabyte: far beyond any message, and well within the size of a file a reader
// may be given (a file over a few MB may be refused whole, before its keys are read).
const std::string kLongKey(1'000'000, 'k');
// Linux limits one argument to 128 KiB (MAX_ARG_STRLEN): the longest the command line holds.
const std::string kLongArgument(100'000, 'k');

TEST(Excerpt, ShortTextIsItselfAndLongTextIsCutWithItsLength) {
  EXPECT_EQ(base::Excerpt("initial.mass_factor"), "initial.mass_factor");
  EXPECT_EQ(base::Excerpt(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(base::Excerpt(std::string(81, 'a')), std::string(80, 'a') + "... (81 bytes)");
  EXPECT_EQ(base::Excerpt("abcdef", 3), "abc... (6 bytes)");
  EXPECT_EQ(base::QuotedExcerpt("abcdef", 3), "'abc... (6 bytes)'");
  // Never half a UTF-8 character: "é" is two bytes, and a cut at 3 keeps one of them.
  EXPECT_EQ(base::Excerpt("éééé", 3), "é... (8 bytes)");
  EXPECT_EQ(base::Excerpt("éééé", 4), "éé... (8 bytes)");
}

// `vtolsim ARGS` is refused with exit 2, a message of at most kMaxMessageBytes that
// contains `expect`, and nothing written at `out`.
void ExpectShortRefusal(const std::string& args, const std::string& expect, const fs::path& out,
                        const std::string& shell_prefix = "") {
  const auto r = RunVtolsim(args, shell_prefix);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 1000);
  EXPECT_LE(r.output.size(), kMaxMessageBytes) << r.output.substr(0, 1000);
  EXPECT_NE(r.output.find(expect), std::string::npos) << r.output.substr(0, 1000);
  EXPECT_NE(r.output.find("kkkk... ("), std::string::npos) << r.output.substr(0, 1000);
  EXPECT_FALSE(fs::exists(out));
}

// `run` of a scene file with `toml` (the long key in it), refused with `expect`.
void ExpectSceneRefused(const std::string& toml, const std::string& expect) {
  TempDir tmp;
  const fs::path scene = tmp.path() / "long.toml";
  WriteFile(scene, toml);
  ExpectShortRefusal("run " + scene.string() + " --no-plots --out " + (tmp.path() / "o").string(),
                     expect, tmp.path() / "o");
}

TEST(LongInput, SceneFileKeysAndValuesAreQuotedAsExcerpts) {
  ExpectSceneRefused(kLongKey + " = 1\n", "long.toml:1: 'kkkk");
  ExpectSceneRefused("[" + kLongKey + "]\nx = 1\n", "(1000000 bytes)' unknown key");
  ExpectSceneRefused("[initial]\n" + kLongKey + " = 1\n", "long.toml:2: 'initial.kkkk");
  ExpectSceneRefused("[aero]\ntrim_velocity = \"" + kLongKey + "\"\n",
                     "'aero.trim_velocity' must be one of \"inertial\", \"air\", not \"kkkk");
  // toml++'s own message quotes the key; cut too.
  ExpectSceneRefused(kLongKey + " = 1\n" + kLongKey + " = 2\n", "long.toml:2: malformed TOML: ");
  // The name, with no --out: the default output directory's refusal.
  TempDir tmp;
  WriteFile(tmp.path() / "named.toml", "name = \"/" + kLongKey + "\"\n");
  ExpectShortRefusal("run named.toml --no-plots", "cannot name the default output directory",
                     tmp.path() / "runs", "cd " + tmp.path().string() + " && ");
}

TEST(LongInput, VehicleFileKeysAreQuotedAsExcerpts) {
  TempDir data;
  fs::copy(DataDir() / "tables", data.path() / "tables");
  fs::copy(DataDir() / "vehicles", data.path() / "vehicles");
  const fs::path vehicle = data.path() / "vehicles/yhc-1a.toml";
  std::string text = ReadFile(vehicle);
  text.replace(text.find("\n[fcs]\n"), 7, "\n[fcs]\n" + kLongKey + " = 1\n");
  WriteFile(vehicle, text);
  TempDir tmp;
  ExpectShortRefusal("run " + ScenePath("run10-nominal.toml") + " --no-plots --data " +
                         data.path().string() + " --out " + (tmp.path() / "o").string(),
                     "(1000004 bytes)' unknown key (see docs/VEHICLES.md", tmp.path() / "o");
}

TEST(LongInput, SweepSpecKeysAreQuotedAsExcerpts) {
  TempDir tmp;
  const fs::path spec = tmp.path() / "spec.toml";
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") + "\"\nruns = 2\n[vary]\n" +
                      kLongKey + " = { dist = \"normal\", mean = 0, sd = 1 }\n");
  ExpectShortRefusal("sweep " + spec.string() + " --no-plots --out " + (tmp.path() / "o").string(),
                     "spec.toml:4: 'kkkk", tmp.path() / "o");
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") + "\"\n" + kLongKey + " = 1\n");
  ExpectShortRefusal("sweep " + spec.string() + " --no-plots --out " + (tmp.path() / "o").string(),
                     "(1000000 bytes)' unknown key (base, runs", tmp.path() / "o");
}

TEST(LongInput, CommandLineArgumentsAreQuotedAsExcerpts) {
  TempDir tmp;
  // Through a file, so that the shell's own command line stays short.
  const fs::path arg = tmp.path() / "argument";
  WriteFile(arg, kLongArgument);
  const std::string run =
      "run " + ScenePath("run10-nominal.toml") + " --no-plots --out " + (tmp.path() / "o").string();
  const fs::path out = tmp.path() / "o";
  ExpectShortRefusal(run + " --set \"$(cat " + arg.string() + ")=1\"", "--set kkkk", out);
  ExpectShortRefusal(run + " --set \"initial.$(cat " + arg.string() + ")=1\"",
                     "' unknown key (see docs/SCENES.md", out);
  ExpectShortRefusal(run + " --set \"gust.1.$(cat " + arg.string() + ")=1\"", "--set gust.1.kkkk",
                     out);
  ExpectShortRefusal(run + " --set \"aero.trim_velocity=$(cat " + arg.string() + ")\"",
                     "not \"kkkk", out);
  ExpectShortRefusal(run + " \"$(cat " + arg.string() + ")\"", "was not expected: kkkk", out);
  ExpectShortRefusal(run + " --dt \"$(cat " + arg.string() + ")\"", "--dt", out);
  ExpectShortRefusal("\"$(cat " + arg.string() + ")\"", "is not a vtolsim command", out);
  const std::string sweep =
      "sweep " + (DataDir() / "studies/mc1000.toml").string() + " --no-plots --out " + out.string();
  ExpectShortRefusal(sweep + " --shard \"$(cat " + arg.string() + ")\"", "--shard 'kkkk", out);
  ExpectShortRefusal(sweep + " --keep-worst 1 --by \"$(cat " + arg.string() + ")\"", "--by 'kkkk",
                     out);
}

}  // namespace
}  // namespace vtol::test
