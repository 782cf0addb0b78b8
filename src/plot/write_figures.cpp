#include "plot/write_figures.h"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "io/input_error.h"
#include "plot/gnuplot_script.h"

namespace vtol::plot {
namespace {

namespace fs = std::filesystem;

// Hidden names in the output directory, so the final rename stays on one file system.
fs::path Temporary(const fs::path& dir, const std::string& name) {
  return dir / fmt::format(".{}.tmp-{}", name, getpid());
}

void RemoveQuietly(const std::vector<fs::path>& paths) {
  std::error_code ignored;
  for (const fs::path& p : paths) fs::remove(p, ignored);
}

// A failed script is kept (outside the output directory) so the failure can be reproduced.
fs::path KeepFailedScript(const fs::path& script) {
  const fs::path kept =
      fs::temp_directory_path() / fmt::format("vtolsim-plot-failed-{}.gp", getpid());
  std::error_code error;
  fs::copy_file(script, kept, fs::copy_options::overwrite_existing, error);
  return error ? fs::path() : kept;
}

}  // namespace

std::vector<fs::path> WriteFigures(const fs::path& out_dir, const std::vector<Figure>& figures,
                                   const PlotOptions& options) {
  fs::create_directories(out_dir);
  std::vector<FigureTarget> targets;
  std::vector<fs::path> temporaries, finals;
  for (const Figure& fig : figures) {
    FigureTarget t{&fig, Temporary(out_dir, fig.stem + ".png"),
                   Temporary(out_dir, fig.stem + ".svg")};
    temporaries.insert(temporaries.end(), {t.png, t.svg});
    finals.insert(finals.end(), {out_dir / (fig.stem + ".png"), out_dir / (fig.stem + ".svg")});
    targets.push_back(t);
  }
  const fs::path script = Temporary(out_dir, "plots.gp");
  temporaries.push_back(script);
  try {
    {
      std::ofstream out(script, std::ios::binary);
      out << GnuplotScript(targets);
      if (!out.flush()) throw std::runtime_error("cannot write " + script.string());
    }
    try {
      RunGnuplotScript(script, options);
    } catch (const InputError&) {
      throw;  // gnuplot missing: nothing to reproduce
    } catch (const std::runtime_error& e) {
      const fs::path kept = KeepFailedScript(script);
      if (kept.empty()) throw;
      throw std::runtime_error(std::string(e.what()) + "\n(script kept as " + kept.string() + ")");
    }
    for (std::size_t i = 0; i + 1 < temporaries.size(); ++i) {
      std::error_code error;
      if (fs::file_size(temporaries[i], error) == 0 || error) {
        throw std::runtime_error("gnuplot wrote no " + finals[i].string());
      }
    }
  } catch (...) {
    RemoveQuietly(temporaries);
    throw;
  }
  for (std::size_t i = 0; i < finals.size(); ++i) fs::rename(temporaries[i], finals[i]);
  RemoveQuietly({script});
  return finals;
}

}  // namespace vtol::plot
