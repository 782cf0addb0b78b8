// The pieces report_page.cpp builds a page from. Every argument named `text` is escaped
// here; one named `html` is markup already built from escaped parts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "report/json_rows.h"
#include "report/report_inputs.h"

namespace vtol::report {

// <section id="ID"><h2>TITLE</h2>HTML</section>; `id` is one of ours, not from a file.
std::string Section(std::string_view id, std::string_view title, const std::string& html);

// A two-column table of key and value, each escaped: <tr><th scope="row">…<td>….
std::string KeyValueTable(const std::vector<JsonRow>& rows, std::string_view css_class);

// A table of a header row and rows of cells, each escaped.
std::string GridTable(const std::vector<std::string>& header,
                      const std::vector<std::vector<std::string>>& rows,
                      std::string_view css_class);

// <h3>NAME</h3><pre>TEXT</pre> of each source file.
std::string SourceBlocks(const std::vector<NamedText>& sources);

// The figures as a grid of <figure><img src="data:image/svg+xml;base64,…">, captioned with
// their file names; "" when there are none.
std::string FigureGrid(const std::vector<NamedText>& figures);

// Each video as a <video controls>: embedded as a data: URI, or linked by its relative,
// percent-encoded file name when it was too large to embed; "" when there are none.
std::string VideoBlocks(const std::vector<Video>& videos);

// The document around `body`: doctype, charset, the policy, the style sheet, the title.
std::string Document(std::string_view title_text, const std::string& generator_text,
                     const std::string& body_html);

}  // namespace vtol::report
