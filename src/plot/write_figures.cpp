#include "plot/write_figures.h"

#include <fstream>
#include <iterator>
#include <string_view>
#include <system_error>

#include "base/checked_file.h"
#include "base/output_errors.h"
#include "base/temporaries.h"
#include "plot/gnuplot_script.h"

namespace vtol::plot {
namespace {

namespace fs = std::filesystem;

void RemoveQuietly(const std::vector<fs::path>& paths) {
  std::error_code ignored;
  for (const fs::path& p : paths) fs::remove(p, ignored);
}

// The last bytes of a file, enough to see how it ends.
std::string Tail(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in.tellg();
  if (size <= 0) return {};
  const std::streamoff n = std::min<std::streamoff>(size, 64);
  in.seekg(size - n);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool Complete(const fs::path& path) {
  static constexpr std::string_view kPngEnd("IEND\xae\x42\x60\x82", 8);
  const std::string tail = Tail(path);
  if (path.extension() == ".png") return tail.ends_with(kPngEnd);
  return tail.find("</svg>") != std::string::npos;
}

}  // namespace

std::vector<fs::path> WriteFigures(const fs::path& out_dir, const std::vector<Figure>& figures,
                                   const PlotOptions& options) {
  base::MakeDirectories(out_dir);
  std::vector<FigureTarget> targets;
  std::vector<fs::path> files;
  for (const Figure& fig : figures) {
    FigureTarget t{&fig, out_dir / (fig.stem + ".png"), out_dir / (fig.stem + ".svg")};
    files.insert(files.end(), {t.png, t.svg});
    targets.push_back(t);
  }
  const fs::path script = out_dir / ".plots.gp";
  try {
    base::WriteWholeFile(script, GnuplotScript(targets));
    RunGnuplotScript(script, options);
    for (const fs::path& f : files) {
      if (!Complete(f)) throw base::OutputFailed("gnuplot wrote an incomplete " + f.string());
    }
  } catch (...) {
    RemoveQuietly(files);
    RemoveQuietly({script});
    throw;
  }
  RemoveQuietly({script});
  return files;
}

}  // namespace vtol::plot
