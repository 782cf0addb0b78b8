// What vtolsim agrees to read before any parser sees it: regular files of a bounded size, and
// TOML of a bounded shape. Each case once crashed or hung the program (issue 17): a dotted
// key of 50,000 parts overflowed toml++'s stack (SIGSEGV), a FIFO as a scene blocked forever,
// /dev/zero read forever. Run through the program, so a crash is an exit code, not this test's.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "helpers.h"

namespace vtol::test {
namespace {

// `vtolsim ARGS` given 20 s at most (exit 124 if it hangs).
CommandResult RunBounded(const std::string& args) {
  return RunVtolsim(args, "timeout 20 ");
}

std::string Repeated(const std::string& part, int n, const std::string& separator) {
  std::string text;
  for (int i = 0; i < n; ++i) text += (i ? separator : "") + part;
  return text;
}

void ExpectRefused(const CommandResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 2000);
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output.substr(0, 2000);
  EXPECT_LT(r.output.size(), 2000u) << "the message echoes the input";
}

TEST(InputLimits, ADottedKeyOfFiftyThousandPartsIsRefusedNotACrash) {
  TempDir dir;
  WriteFile(dir.path() / "deep.toml", Repeated("a", 50000, ".") + " = 1\n");
  ExpectRefused(RunBounded("run " + (dir.path() / "deep.toml").string() + " --no-plots --out " +
                           (dir.path() / "out").string()),
                "deep.toml:1: a key of more than 8 dotted parts");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out"));
}

TEST(InputLimits, DeeplyNestedHeadersAndArraysAreRefusedNotACrash) {
  TempDir dir;
  WriteFile(dir.path() / "header.toml", "name = \"x\"\n[" + Repeated("a", 50000, ".") + "]\n");
  ExpectRefused(RunBounded("run " + (dir.path() / "header.toml").string() + " --no-plots"),
                "header.toml:2: a key of more than 8 dotted parts");
  WriteFile(dir.path() / "arrays.toml", "x = " + std::string(50000, '[') + "\n");
  ExpectRefused(RunBounded("run " + (dir.path() / "arrays.toml").string() + " --no-plots"),
                "arrays.toml:1: brackets nest deeper than 8 levels");
  // Inline tables in a vehicle file, and a --set value, the same.
  ExpectRefused(RunBounded("run " + ScenePath("run11-high50.toml") +
                           " --no-plots --set 'wind.wx_mps=" + std::string(50000, '{') + "'"),
                "brackets nest deeper than 8 levels");
}

TEST(InputLimits, DotsInStringsCommentsAndNumbersAreNotKeyParts) {
  TempDir dir;
  WriteFile(dir.path() / "ok.toml",
            "name = \"a.b.c.d.e.f.g.h.i.j\"  # a.b.c.d.e.f.g.h.i.j\n"
            "description = '''x.x.x.x.x.x.x.x.x.x\n[[[[[[[[[[[[\n'''\n"
            "[initial]\naltitude_offset_m = 10.25\n[sim]\nstop_x_m = -3400.5\n");
  const CommandResult r = RunBounded("run " + (dir.path() / "ok.toml").string() +
                                     " --no-plots --out " + (dir.path() / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// Found by review: keys of digits (whose dots the first check took for a number's), a
// multi-line string closed by more than three quotes (the scan resumed inside a string that
// was not there and skipped the next line), and a line break in a --set value.
TEST(InputLimits, NoStringOrNumberHidesADeepKey) {
  TempDir dir;
  const std::string deep = Repeated("1", 50000, ".");
  const auto refused = [&](const std::string& name, const std::string& text, int line) {
    WriteFile(dir.path() / name, text);
    ExpectRefused(RunBounded("run " + (dir.path() / name).string() + " --no-plots"),
                  name + ":" + std::to_string(line) + ": a key of more than 8 dotted parts");
  };
  refused("digits.toml", deep + " = 1\n", 1);
  refused("digit-header.toml", "[" + deep + "]\n", 1);
  refused("literal.toml", "name = '''a''''\n" + deep + " = 1\n", 2);
  refused("basic.toml", "name = \"\"\"a\"\"\"\"\n" + deep + " = 1\n", 2);
  refused("unclosed.toml", "name = \"a\\\n" + deep + " = 1\n", 2);
  ExpectRefused(RunBounded("run " + ScenePath("run11-high50.toml") +
                           " --no-plots --set \"$(printf 'sim.dt_s=0.01\\n" + deep + "=1')\""),
                "a setting is one line");
  // Dotted keys of an inline table on one line are keys of their own: 10 dots in all, no key
  // of more than 3 parts.
  WriteFile(dir.path() / "inline.toml",
            "vehicle = {fcs.k_ivx = 0.1, fcs.t_q = 0.5, fcs.k_theta = 50.8, fcs.k_z = 1.6, "
            "fcs.k_itheta = 0.2}\n");
  const CommandResult ok = RunBounded("run " + (dir.path() / "inline.toml").string() +
                                      " --no-plots --out " + (dir.path() / "out").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

TEST(InputLimits, AFifoOrADeviceIsNotAScene) {
  TempDir dir;
  const auto fifo = dir.path() / "scene.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectRefused(RunBounded("run " + fifo.string() + " --no-plots"),
                "the scene file is a FIFO (named pipe), not a regular file");
  ExpectRefused(RunBounded("run /dev/zero --no-plots"), "the scene file is a device");
  // A study spec and a vehicle file alike.
  ExpectRefused(RunBounded("sweep " + fifo.string() + " --no-plots"), "is a FIFO");
  WriteFile(dir.path() / "v.toml", "[vehicle]\nfile = \"" + fifo.string() + "\"\n");
  ExpectRefused(RunBounded("run " + (dir.path() / "v.toml").string() + " --no-plots"),
                "the vehicle file is a FIFO");
}

// Found by review: a file that says it is empty and is not (/proc's) was read whole, into
// std::bad_alloc; the JSON files beside a log were opened without the regular-file check,
// so a FIFO as summary.json hung `plot`.
TEST(InputLimits, WhatIsReadIsBoundedHoweverBigTheFileSaysItIs) {
  ExpectRefused(RunBounded("run /proc/self/pagemap --no-plots"),
                "the scene file is more than 4194304 bytes");
  TempDir dir;
  const CommandResult run = RunBounded("run " + ScenePath("run11-high50.toml") +
                                       " --no-plots --out " + (dir.path() / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::filesystem::remove(dir.path() / "run" / "summary.json");
  ASSERT_EQ(::mkfifo((dir.path() / "run" / "summary.json").c_str(), 0600), 0);
  ExpectRefused(RunBounded("plot " + (dir.path() / "run").string() + " --out " +
                           (dir.path() / "plots").string()),
                "the run summary is a FIFO (named pipe), not a regular file");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "plots"));
}

TEST(InputLimits, AHugeSceneFileIsRefusedBeforeItIsRead) {
  TempDir dir;
  WriteFile(dir.path() / "big.toml", "# " + std::string(5 << 20, 'x') + "\n");
  ExpectRefused(RunBounded("run " + (dir.path() / "big.toml").string() + " --no-plots"),
                "bytes; vtolsim reads one of at most 4194304 bytes");
}

}  // namespace
}  // namespace vtol::test
