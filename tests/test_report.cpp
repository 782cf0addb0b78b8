// The report page's writer (src/report/): escaping, the figures and the video embedded byte
// for byte, and the tables holding the files' numbers exactly. The page is read back with
// the test's own parser and base64 decoder (report_html_parse.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "report/html_text.h"
#include "report/json_rows.h"
#include "report/report_page.h"
#include "report_html_parse.h"

namespace vtol::test {
namespace {

using report::EscapeHtml;

// Every tag the writer makes; any other in a page came from a file.
const std::set<std::string>& OurTags() {
  static const std::set<std::string> tags = [] {
    std::set<std::string> t;
    for (const char* name :
         {"!doctype", "html", "head",       "meta",  "title", "style", "body",    "header",
          "h1",       "h2",   "h3",         "p",     "nav",   "a",     "section", "div",
          "figure",   "img",  "figcaption", "table", "thead", "tbody", "tr",      "th",
          "td",       "pre",  "code",       "video", "footer"}) {
      t.insert(name);
      if (name[0] != '!') t.insert(std::string("/") + name);
    }
    return t;
  }();
  return tags;
}

TEST(ReportHtml, EscapesMarkupQuotesAndAmpersands) {
  EXPECT_EQ(EscapeHtml("<script>alert(\"x\")</script> & 'y'"),
            "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt; &amp; &#39;y&#39;");
  EXPECT_EQ(EscapeHtml("δh = 0.40 m, ±3σ"), "δh = 0.40 m, ±3σ");  // UTF-8 kept
  EXPECT_EQ(EscapeHtml("a\tb\nc\r"), "a\tb\nc\r");
}

TEST(ReportHtml, InvalidUtf8AndControlCharactersBecomeReplacementCharacters) {
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(EscapeHtml(std::string("a\0b", 3)), "a" + fffd + "b");
  EXPECT_EQ(EscapeHtml("\x1B[31m"), fffd + "[31m");
  EXPECT_EQ(EscapeHtml("\xFF"), fffd);
  // An overlong '<' (C0 BC) must not come out as '<'; nor a surrogate (ED A0 80), nor a
  // sequence cut short at the end.
  EXPECT_EQ(EscapeHtml("\xC0\xBC"), fffd + fffd);
  EXPECT_EQ(EscapeHtml("\xED\xA0\x80"), fffd + fffd + fffd);
  EXPECT_EQ(EscapeHtml("x\xCE"), "x" + fffd);
  EXPECT_EQ(EscapeHtml("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // above U+10FFFF
  EXPECT_EQ(EscapeHtml("\xF0\x9F\x9A\x81"), "\xF0\x9F\x9A\x81");         // U+1F681, kept
}

TEST(ReportHtml, Base64IsRfc4648) {
  // RFC 4648 section 10's test vectors.
  const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                    {"f", "Zg=="},
                                                                    {"fo", "Zm8="},
                                                                    {"foo", "Zm9v"},
                                                                    {"foob", "Zm9vYg=="},
                                                                    {"fooba", "Zm9vYmE="},
                                                                    {"foobar", "Zm9vYmFy"}};
  for (const auto& [text, encoded] : vectors) EXPECT_EQ(report::Base64(text), encoded) << text;
  std::string bytes;
  for (int b = 0; b < 256; ++b) bytes += static_cast<char>(b);
  EXPECT_EQ(DecodeBase64(report::Base64(bytes)), bytes);
}

TEST(ReportHtml, FileNamesArePercentEncodedIntoOneRelativeName) {
  EXPECT_EQ(report::PercentEncodeFileName("approach.mp4"), "approach.mp4");
  EXPECT_EQ(report::PercentEncodeFileName("a b:c\".mp4"), "a%20b%3Ac%22.mp4");
  EXPECT_EQ(report::PercentEncodeFileName("javascript:x/../y"), "javascript%3Ax%2F..%2Fy");
  EXPECT_EQ(report::PercentEncodeFileName("δ.mp4"), "%CE%B4.mp4");
}

TEST(ReportJson, FlattenGivesEveryLeafWithTheFilesNumberText) {
  const auto j = nlohmann::json::parse(
      R"({"a": {"b": 0.1, "c": [1, "two", null]}, "d": true, "e": {}, "f": [],
          "g": -2.5839999999999996})");
  const std::vector<report::JsonRow> rows = report::FlattenJson(j);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"a.b", "0.1"}, {"a.c[0]", "1"}, {"a.c[1]", "two"}, {"a.c[2]", "null"},
      {"d", "true"},  {"e", "{}"},     {"f", "[]"},       {"g", "-2.5839999999999996"}};
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].key, expected[i].first);
    EXPECT_EQ(rows[i].value, expected[i].second);
  }
}

// A run whose every text is an attempt at markup.
report::ReportInputs HostileRun() {
  const std::string attack =
      "</title></style><script>alert(1)</script><img src=x onerror=alert(2)>\"'&";
  report::ReportInputs in;
  in.kind = report::DirectoryKind::kRun;
  in.directory = "runs/" + attack;
  in.generator = "vtolsim test";
  in.summary = {{"scene", attack},
                {"description", attack},
                {"status", attack},
                {"reason", attack},
                {attack, {{attack, 1.5}}},
                {"warnings", {attack}},
                {"provenance", {{"command", attack}}}};
  in.sources = {{"scene.toml", "name = \"" + attack + "\"\n</pre>" + attack}};
  in.figures = {{attack + ".svg",
                 "<svg xmlns=\"http://www.w3.org/2000/svg\"><script>alert(3)"
                 "</script></svg>"}};
  in.videos = {{attack + ".mp4", 20u << 20, std::nullopt}};  // linked
  return in;
}

TEST(ReportPage, NoTextFromAFileBecomesMarkup) {
  const std::string page = report::ReportPage(HostileRun());
  for (const std::string& tag : TagNames(page)) {
    EXPECT_TRUE(OurTags().count(tag)) << "a tag not of ours: <" << tag;
  }
  EXPECT_EQ(std::count(page.begin(), page.end(), '<'), static_cast<long>(TagNames(page).size()));
  // The scene's name is in the page as text, and in the title.
  EXPECT_NE(page.find("<title>vtolsim report: &lt;/title&gt;&lt;/style&gt;&lt;script&gt;"),
            std::string::npos);
  // The figure's own script is only inside its data: URI, never markup of the page, and its
  // name did not leave the alt attribute's quotes.
  const auto images = InlinedImages(page);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images.begin()->first, HostileRun().figures[0].name);
  // The linked video's name is one percent-encoded relative file name.
  EXPECT_NE(page.find("src=\"%3C%2Ftitle%3E%3C%2Fstyle%3E%3Cscript%3Ealert%281%29"),
            std::string::npos);
  // The page allows no script even if one were there.
  EXPECT_NE(page.find("Content-Security-Policy\" content=\"default-src 'none';"),
            std::string::npos);
}

TEST(ReportPage, EverySvgIsInlinedByteForByteAndASmallVideoEmbedded) {
  report::ReportInputs in;
  in.kind = report::DirectoryKind::kRun;
  in.summary = {{"scene", "s"}};
  std::string binary;
  for (int b = 0; b < 256; ++b) binary += static_cast<char>(b);
  in.figures = {{"altitude.svg", "<svg>a & é</svg>"}, {"vx.svg", "<svg>" + binary + "</svg>"}};
  in.videos = {{"approach.mp4", binary.size(), binary}};
  const std::string page = report::ReportPage(in);
  const auto images = InlinedImages(page);
  ASSERT_EQ(images.size(), in.figures.size());
  for (const report::NamedText& f : in.figures) {
    ASSERT_TRUE(images.count(f.name)) << f.name;
    EXPECT_EQ(images.at(f.name), f.text) << f.name;
  }
  const std::string src = "<video controls preload=\"metadata\" src=\"data:video/mp4;base64,";
  const std::size_t at = page.find(src);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = page.find('"', at + src.size());
  EXPECT_EQ(DecodeBase64(page.substr(at + src.size(), end - at - src.size())), binary);
}

TEST(ReportPage, SummaryTableHoldsEveryLeafOfSummaryJsonWithItsNumber) {
  report::ReportInputs in;
  in.kind = report::DirectoryKind::kRun;
  in.summary = nlohmann::json::parse(R"({
    "scene": "run24-updraft5", "status": "reached-stop",
    "terminal": {"dh_m": 188.02345678901234, "dvx_mps": -7.7218, "dvz_mps": -2.5839999999999996,
                 "t_s": 96.0},
    "touchdown": null, "limits": {"collective_min_s": 96.01, "vxc_max_s": 0},
    "fuel_burned_kg": 1e-300, "steps": 11600, "warnings": ["a < b"],
    "provenance": {"version": "0.1"}})");
  const std::string page = report::ReportPage(in);
  const auto rows = TableRows(page, "summary");
  // Truth: nlohmann's own flattening into JSON pointers, provenance left out.
  nlohmann::json expected = in.summary;
  expected.erase("provenance");
  const nlohmann::json leaves = expected.flatten();
  ASSERT_EQ(rows.size(), leaves.size());
  std::size_t numbers = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 2u);
    const std::string pointer = JsonPointerOf(row[0]);
    ASSERT_TRUE(leaves.contains(pointer)) << row[0];
    const nlohmann::json& value = leaves.at(pointer);
    if (value.is_number()) {
      EXPECT_EQ(std::stod(row[1]), value.get<double>()) << row[0];
      ++numbers;
    } else if (value.is_string()) {
      EXPECT_EQ(row[1], value.get<std::string>()) << row[0];
    }
  }
  EXPECT_EQ(numbers, 8u);
  EXPECT_EQ(TableRows(page, "provenance").size(), 1u);
}

TEST(ReportPage, StudyStatisticsTableHoldsStatsJsonsNumbers) {
  report::ReportInputs in;
  in.kind = report::DirectoryKind::kStudy;
  in.study = {{"spec_name", "mc.toml"}, {"cases", 3}};
  in.stats = nlohmann::json::parse(R"({
    "cases": 3, "status": {"reached-stop": 2, "diverged": 1},
    "columns": {"terminal.dh_m": {"n": 2, "mean": 0.25, "sd": 0.1, "min": 0.1, "max": 0.4,
                  "mean_minus_3sd": -0.05, "mean_plus_3sd": 0.55,
                  "percentiles": {"0.1": 0.1003, "5": 0.115, "50": 0.25, "99.9": 0.3997}}},
    "touchdown.cep": {"aim_x_m": 0, "cep50_m": null, "cep95_m": null}})");
  const std::string page = report::ReportPage(in);
  const auto rows = TableRows(page, "stats");
  ASSERT_EQ(rows.size(), 2u);  // header, one column
  const std::vector<std::string> header = {"column", "n",    "mean",       "sd",
                                           "min",    "p0.1", "p5",         "p50",
                                           "p99.9",  "max",  "mean − 3sd", "mean + 3sd"};
  EXPECT_EQ(rows[0], header);
  const std::vector<double> expected = {2,    0.25,   0.1, 0.1,   0.1003, 0.115,
                                        0.25, 0.3997, 0.4, -0.05, 0.55};
  ASSERT_EQ(rows[1].size(), header.size());
  EXPECT_EQ(rows[1][0], "terminal.dh_m");
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(std::stod(rows[1][i + 1]), expected[i]) << header[i + 1];
  }
  const auto counts = TableRows(page, "counts");
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[1], (std::vector<std::string>{"diverged", "1"}));
  EXPECT_EQ(counts[2], (std::vector<std::string>{"reached-stop", "2"}));
}

}  // namespace
}  // namespace vtol::test
