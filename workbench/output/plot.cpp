#include "workbench/output/plot.hpp"

#include "workbench/base/error.hpp"
#include "workbench/output/gauge_record.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

namespace sb {
namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s)
    q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

} // namespace

void render_plot(const Plot& plot, const std::filesystem::path& stem) {
  // One data block per series (gnuplot's `index`), blank-line separated.
  std::string data;
  for (const auto& s : plot.series) {
    data += "# " + s.label + "\n";
    const bool band = !s.y_high.empty();
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        data += fmt::format("{:.9e} {:.9e}", s.x[i], s.y[i]);
        if (band) data += fmt::format(" {:.9e}", i < s.y_high.size() ? s.y_high[i] : s.y[i]);
        data += "\n";
      }
    data += "\n\n";
  }
  const auto dat = stem.string() + ".dat";
  write_file_atomically(dat, data);

  std::string plot_cmd = "plot ";
  for (size_t i = 0; i < plot.series.size(); ++i)
    plot_cmd += plot.series[i].y_high.empty()
                    ? fmt::format("{}{} index {} with {} lw 2 title {}", i ? ", " : "", quoted(dat),
                                  i, plot.series[i].style, quoted(plot.series[i].label))
                    : fmt::format("{}{} index {} using 1:2:3 with filledcurves fs transparent "
                                  "solid 0.25 noborder title {}",
                                  i ? ", " : "", quoted(dat), i, quoted(plot.series[i].label));
  std::string common = fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset grid\n"
                                   "set key outside right top\n",
                                   quoted(plot.title), quoted(plot.xlabel), quoted(plot.ylabel));
  if (plot.logx) common += "set logscale x\n";
  if (plot.logy) common += "set logscale y\n";
  std::string script;
  script += "set terminal pngcairo noenhanced size 900,520 font 'sans,10'\n";
  script += "set output " + quoted(stem.string() + ".png") + "\n" + common + plot_cmd + "\n";
  script += "set terminal svg noenhanced size 900,520 font 'sans,10'\n";
  script += "set output " + quoted(stem.string() + ".svg") + "\n" + plot_cmd + "\n";
  const auto gp = stem.string() + ".gp";
  write_file_atomically(gp, script);
  const std::string cmd = "gnuplot " + quoted(gp) + " 2>" + quoted(stem.string() + ".log");
  if (std::system(cmd.c_str()) != 0)
    throw RunError(fmt::format("gnuplot failed on {} (see {}.log)", gp, stem.string()));
}

} // namespace sb
