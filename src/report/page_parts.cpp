#include "report/page_parts.h"

#include <fmt/format.h>

#include "report/html_text.h"

namespace vtol::report {
namespace {

// Nothing may run or be fetched: images only from data: URIs, a video from data: or a
// file beside the page, the style sheet inline. A page that somehow held a script would
// still not run it.
constexpr std::string_view kContentSecurityPolicy =
    "default-src 'none'; img-src data:; media-src 'self' data: file:; "
    "style-src 'unsafe-inline'";

// Two figures a row, scaled to the column; tables compact; numbers in tabular figures.
constexpr std::string_view kStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 16px 24px; color: #111; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 18px; border-bottom: 1px solid #bbb; margin: 20px 0 8px; }
h3 { font-size: 15px; margin: 12px 0 4px; }
header p { margin: 2px 0; }
nav { margin: 8px 0; font-size: 14px; }
nav a { margin-right: 12px; }
.status { font-weight: bold; }
.figures { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 12px;
           align-items: start; }
figure { margin: 0; }
figure img { display: block; width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 13px; color: #444; }
table { border-collapse: collapse; font-size: 13px; margin: 4px 0 8px; }
th, td { border: 1px solid #ccc; padding: 2px 8px; text-align: left; vertical-align: top; }
td { font-variant-numeric: tabular-nums; }
thead th { background: #f0f0f0; }
.scroll { overflow-x: auto; max-width: 100%; }
pre { background: #f6f6f6; padding: 8px; font-size: 12px; overflow-x: auto; }
video { max-width: 100%; }
footer { margin-top: 24px; font-size: 12px; color: #555; }
)";

}  // namespace

std::string Section(std::string_view id, std::string_view title, const std::string& html) {
  return fmt::format("<section id=\"{}\">\n<h2>{}</h2>\n{}</section>\n", id, EscapeHtml(title),
                     html);
}

std::string KeyValueTable(const std::vector<JsonRow>& rows, std::string_view css_class) {
  std::string out = fmt::format("<table class=\"{}\">\n", css_class);
  for (const JsonRow& row : rows) {
    out += fmt::format("<tr><th scope=\"row\">{}</th><td>{}</td></tr>\n", EscapeHtml(row.key),
                       EscapeHtml(row.value));
  }
  return out + "</table>\n";
}

std::string GridTable(const std::vector<std::string>& header,
                      const std::vector<std::vector<std::string>>& rows,
                      std::string_view css_class) {
  std::string out = fmt::format("<table class=\"{}\">\n<thead><tr>", css_class);
  for (const std::string& h : header) out += "<th>" + EscapeHtml(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const std::vector<std::string>& row : rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + EscapeHtml(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

std::string SourceBlocks(const std::vector<NamedText>& sources) {
  std::string out;
  for (const NamedText& s : sources) {
    out += fmt::format("<h3>{}</h3>\n<pre>{}</pre>\n", EscapeHtml(s.name), EscapeHtml(s.text));
  }
  return out;
}

std::string FigureGrid(const std::vector<NamedText>& figures) {
  if (figures.empty()) return "";
  std::string out = "<div class=\"figures\">\n";
  for (const NamedText& f : figures) {
    const std::string name = EscapeHtml(f.name);
    out += fmt::format(
        "<figure><img alt=\"{0}\" src=\"data:image/svg+xml;base64,{1}\">"
        "<figcaption>{0}</figcaption></figure>\n",
        name, Base64(f.text));
  }
  return out + "</div>\n";
}

std::string VideoBlocks(const std::vector<Video>& videos) {
  std::string out;
  for (const Video& v : videos) {
    const std::string name = EscapeHtml(v.name);
    if (v.mp4) {
      out += fmt::format(
          "<h3>{}</h3>\n<video controls preload=\"metadata\" "
          "src=\"data:video/mp4;base64,{}\"></video>\n",
          name, Base64(*v.mp4));
    } else {
      out += fmt::format(
          "<h3>{0}</h3>\n<p>{1:.1f} MB, too large to embed: linked, so it plays while this "
          "page lies beside {0}.</p>\n<video controls preload=\"metadata\" "
          "src=\"{2}\"></video>\n",
          name, static_cast<double>(v.bytes) / 1e6, PercentEncodeFileName(v.name));
    }
  }
  return out;
}

std::string Document(std::string_view title_text, const std::string& generator_text,
                     const std::string& body_html) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"{}\">\n"
      "<meta name=\"generator\" content=\"{}\">\n<title>{}</title>\n<style>{}</style>\n"
      "</head>\n<body>\n{}<footer>Written by {} (vtolsim report; docs/REPORT.md).</footer>\n"
      "</body>\n</html>\n",
      kContentSecurityPolicy, EscapeHtml(generator_text), EscapeHtml(title_text), kStyle, body_html,
      EscapeHtml(generator_text));
}

}  // namespace vtol::report
