#include "report/report_page.h"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "base/csv.h"
#include "report/html_text.h"
#include "report/json_rows.h"
#include "report/page_parts.h"

namespace vtol::report {
namespace {

// The text of a member of `j`, or "" when it is absent or not a string.
std::string StringOf(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

// A number's text as the file writes it ("" when absent), for the tables of a study.
std::string NumberText(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it == j.end() ? "" : it->dump();
}

std::string Navigation(const std::vector<std::pair<std::string_view, std::string_view>>& links) {
  std::string out = "<nav>";
  for (const auto& [id, title] : links) out += fmt::format("<a href=\"#{}\">{}</a>", id, title);
  return out + "</nav>\n";
}

std::string Heading(const std::string& title, const std::vector<std::string>& lines,
                    const std::string& status, const ReportInputs& in) {
  std::string out = "<header>\n<h1>" + EscapeHtml(title) + "</h1>\n";
  for (const std::string& line : lines) {
    if (!line.empty()) out += "<p>" + EscapeHtml(line) + "</p>\n";
  }
  if (!status.empty()) out += "<p class=\"status\">" + EscapeHtml(status) + "</p>\n";
  out += "<p>Directory: <code>" + EscapeHtml(in.directory) + "</code></p>\n</header>\n";
  return out;
}

// A number of `j` to two decimals with its sign ("?" when absent), for the heading: the
// exact numbers are in the summary table.
std::string Rounded(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? fmt::format("{:+.2f}", it->get<double>()) : "?";
}

// "status: reached-stop; terminal errors at x = -600 m: δh +0.40 m, ... (TR-64: ...)" for a
// run's heading: the outcome at a glance.
std::string RunStatusLine(const nlohmann::json& s) {
  std::string line = "status: " + StringOf(s, "status");
  if (const std::string reason = StringOf(s, "reason"); !reason.empty())
    line += " (" + reason + ")";
  if (const auto t = s.find("terminal"); t != s.end() && t->is_object()) {
    line += fmt::format("; terminal errors at x = {} m: δh {} m, δV_x {} m/s, δV_z {} m/s",
                        NumberText(*t, "x_m"), Rounded(*t, "dh_m"), Rounded(*t, "dvx_mps"),
                        Rounded(*t, "dvz_mps"));
    if (const auto r = s.find("report"); r != s.end() && r->is_object()) {
      line += fmt::format(" (TR-64: {}, {}, {})", Rounded(*r, "dh_m"), Rounded(*r, "dvx_mps"),
                          Rounded(*r, "dvz_mps"));
    }
  }
  if (const auto td = s.find("touchdown"); td != s.end() && td->is_object()) {
    line += fmt::format("; touchdown {} at x = {} m, sink {} m/s", StringOf(*td, "outcome"),
                        Rounded(*td, "x_m"), Rounded(*td, "vz_mps"));
  }
  return line;
}

std::string RunPage(const ReportInputs& in) {
  const nlohmann::json& s = in.summary;
  const std::string scene = StringOf(s, "scene");
  std::string body = Heading("Run: " + scene, {StringOf(s, "description")}, RunStatusLine(s), in);
  body += Navigation({{"figures", "Figures"},
                      {"video", "Video"},
                      {"summary", "Summary"},
                      {"scene", "Scene"},
                      {"provenance", "Provenance"}});
  body += Section("figures", "Figures",
                  in.figures.empty() ? "<p>No figures: draw them with <code>vtolsim plot "
                                       "DIR</code>.</p>\n"
                                     : FigureGrid(in.figures));
  body += Section("video", "Video",
                  in.videos.empty() ? "<p>No video: film one with <code>vtolsim render DIR "
                                      "--video DIR/approach.mp4</code>.</p>\n"
                                    : VideoBlocks(in.videos));
  nlohmann::json summary = s;
  summary.erase("provenance");
  body +=
      Section("summary", "Summary (summary.json)", KeyValueTable(FlattenJson(summary), "summary"));
  body += Section("scene", "Scene",
                  in.sources.empty() ? "<p>No scene.toml.</p>\n" : SourceBlocks(in.sources));
  const auto provenance = s.find("provenance");
  body += Section("provenance", "Provenance (summary.json)",
                  provenance == s.end()
                      ? "<p>None recorded.</p>\n"
                      : KeyValueTable(FlattenJson(*provenance, "provenance"), "provenance"));
  return Document("vtolsim report: " + scene, in.generator, body);
}

// A count object of stats.json ("status", "touchdown.outcome") as rows.
std::string CountTable(const nlohmann::json& stats, const char* key, std::string_view label) {
  const auto it = stats.find(key);
  if (it == stats.end() || !it->is_object() || it->empty()) return "";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, count] : it->items()) rows.push_back({name, count.dump()});
  return GridTable({std::string(label), "cases"}, rows, "counts");
}

// The percentile labels of any column of stats.json, in increasing order ("0.1" .. "99.9").
std::vector<std::string> PercentileLabels(const nlohmann::json& columns) {
  std::vector<std::pair<double, std::string>> labels;
  for (const auto& [name, column] : columns.items()) {
    const auto p = column.find("percentiles");
    if (p == column.end() || !p->is_object()) continue;
    for (const auto& item : p->items()) {
      // (A name, not a structured binding: clang 14's lambdas cannot capture one.)
      const std::string& label = item.key();
      double at = 0;
      if (!base::ParseCsvNumber(label, &at)) continue;
      if (std::none_of(labels.begin(), labels.end(),
                       [&](const auto& l) { return l.second == label; })) {
        labels.emplace_back(at, label);
      }
    }
  }
  std::sort(labels.begin(), labels.end());
  std::vector<std::string> out;
  for (const auto& l : labels) out.push_back(l.second);
  return out;
}

std::string StatisticsTables(const nlohmann::json& stats) {
  std::string out = fmt::format("<p>{} cases.</p>\n", NumberText(stats, "cases"));
  out += CountTable(stats, "status", "status");
  out += CountTable(stats, "touchdown.outcome", "touchdown outcome");
  if (const auto cep = stats.find("touchdown.cep"); cep != stats.end() && cep->is_object()) {
    out += "<h3>Touchdown CEP</h3>\n" + KeyValueTable(FlattenJson(*cep), "cep");
  }
  const auto columns = stats.find("columns");
  if (columns == stats.end() || !columns->is_object()) return out;
  const std::vector<std::string> percentiles = PercentileLabels(*columns);
  std::vector<std::string> header = {"column", "n", "mean", "sd", "min"};
  for (const std::string& p : percentiles) header.push_back("p" + p);
  header.insert(header.end(), {"max", "mean − 3sd", "mean + 3sd"});
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, column] : columns->items()) {
    std::vector<std::string> row = {name, NumberText(column, "n"), NumberText(column, "mean"),
                                    NumberText(column, "sd"), NumberText(column, "min")};
    const auto p = column.find("percentiles");
    for (const std::string& label : percentiles) {
      row.push_back(p != column.end() && p->is_object() ? NumberText(*p, label) : "");
    }
    row.insert(row.end(), {NumberText(column, "max"), NumberText(column, "mean_minus_3sd"),
                           NumberText(column, "mean_plus_3sd")});
    rows.push_back(std::move(row));
  }
  // Exact numbers make a wide table: it scrolls on its own, under the page's width.
  return out + "<h3>Every numeric column of cases.csv</h3>\n<div class=\"scroll\">\n" +
         GridTable(header, rows, "stats") + "</div>\n";
}

// worst.csv as a table, its fields as base::ReadCsv reads them.
std::string WorstTable(const NamedText& csv) {
  std::vector<std::vector<std::string>> lines;
  std::vector<std::string_view> fields;
  std::string_view text = csv.text;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    base::SplitCsvLine(line, &fields);
    lines.emplace_back(fields.begin(), fields.end());
  }
  if (lines.empty()) return "";
  const std::vector<std::string> header = lines.front();
  lines.erase(lines.begin());
  return GridTable(header, lines, "worst") +
         "<p>Each is a run directory under <code>worst/</code>: <code>vtolsim report "
         "DIR/worst/case-NNNN</code> after <code>vtolsim plot</code> of it.</p>\n";
}

std::string StudyPage(const ReportInputs& in) {
  const std::string spec = StringOf(in.study, "spec_name");
  std::string body = Heading("Study: " + spec, {NumberText(in.study, "cases") + " cases"}, "", in);
  body += Navigation({{"statistics", "Statistics"},
                      {"figures", "Figures"},
                      {"worst", "Worst cases"},
                      {"spec", "Spec and base scene"},
                      {"provenance", "Study record"}});
  body += Section("statistics", "Statistics (stats.json)", StatisticsTables(in.stats));
  body += Section("figures", "Figures",
                  in.figures.empty() ? "<p>No figures: draw them with <code>vtolsim plot "
                                       "DIR</code>.</p>\n"
                                     : FigureGrid(in.figures));
  if (!in.videos.empty()) body += Section("video", "Video", VideoBlocks(in.videos));
  body += Section("worst", "Worst cases (worst/worst.csv)",
                  in.worst_csv ? WorstTable(*in.worst_csv)
                               : "<p>None kept (<code>vtolsim sweep --keep-worst K --by "
                                 "COLUMN</code>).</p>\n");
  body += Section("spec", "Spec and base scene", SourceBlocks(in.sources));
  body += Section("provenance", "Study record (study.json)",
                  KeyValueTable(FlattenJson(in.study), "provenance"));
  return Document("vtolsim report: " + spec, in.generator, body);
}

}  // namespace

std::string ReportPage(const ReportInputs& in) {
  return in.kind == DirectoryKind::kRun ? RunPage(in) : StudyPage(in);
}

}  // namespace vtol::report
