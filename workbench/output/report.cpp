#include "workbench/output/report.hpp"

#include "workbench/analysis/compare.hpp"
#include "workbench/base/error.hpp"
#include "workbench/base/text.hpp"
#include "workbench/output/plot.hpp"

#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace sb {
namespace fs = std::filesystem;

std::string base64_encode(const std::string& in) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    for (int k = 3; k >= 0; --k)
      out += table[(n >> (6 * k)) & 63];
  }
  if (i < in.size()) {
    unsigned n = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) n |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < in.size() ? table[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

Series history_series(const GaugeRecord& record, size_t gauge, const std::string& label) {
  Series s{label, {}, {}, "lines"};
  for (size_t k = 0; k < record.time.size(); ++k) {
    s.x.push_back(record.time[k] * 1e6);
    s.y.push_back(record.stress[gauge][k] * 1e-9);
  }
  return s;
}

std::string html_figure(const fs::path& png, const std::string& caption) {
  std::ifstream in(png, std::ios::binary);
  if (!in) throw RunError(fmt::format("report: plot {} was not written", png.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  fs::path svg = png;
  svg.replace_extension(".svg");
  return fmt::format("<figure><img alt=\"{0}\" src=\"data:image/png;base64,{1}\">"
                     "<figcaption>{0} (<a href=\"{2}\">SVG</a>)</figcaption></figure>\n",
                     caption, base64_encode(ss.str()),
                     fs::relative(svg, png.parent_path().parent_path()).string());
}

namespace {

// The quantity a pointer names: its last segment, or for ".../<q>/<pair>/abs" the <q>.
std::string quantity_of(const std::string& pointer) {
  std::string p = pointer;
  if (ends_with(p, "/abs")) {
    p = p.substr(0, p.size() - 4);
    p = p.substr(0, p.rfind('/'));
  }
  return p.substr(p.rfind('/') + 1);
}

std::string shown(const std::string& pointer, double v) {
  if (ends_with(pointer, "/pct")) return fmt::format("{:+.2f} %", v);
  return display_quantity(quantity_of(pointer), v, "&micro;");
}
} // namespace

std::string html_number(const nlohmann::json& summary, const std::string& pointer,
                        const std::string& ci_pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (!summary.contains(p) || !summary[p].is_number()) return "<td>-</td>";
  const double v = summary[p].get<double>();
  std::string ci;
  if (!ci_pointer.empty()) {
    const nlohmann::json::json_pointer c(ci_pointer);
    if (summary.contains(c) && summary[c].is_number()) {
      const double h = summary[c].get<double>();
      ci = fmt::format(
          " <span class=\"ci\" data-key=\"{}\" data-value=\"{:.17g}\">&plusmn; {}</span>",
          ci_pointer, h,
          ends_with(pointer, "/pct") ? fmt::format("{:.2f} %", h) : shown(pointer, h));
    }
  }
  return fmt::format("<td class=\"num\" data-key=\"{}\" data-value=\"{:.17g}\">{}{}</td>", pointer,
                     v, shown(pointer, v), ci);
}

std::string html_page(const std::string& title, const std::string& body) {
  return fmt::format(R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{0}</title>
<style>
body {{ font-family: sans-serif; margin: 2em; max-width: 1100px; }}
table {{ border-collapse: collapse; margin: 1em 0; }}
td, th {{ border: 1px solid #bbb; padding: 0.25em 0.6em; }}
td.num {{ text-align: right; font-variant-numeric: tabular-nums; }}
figure img {{ max-width: 100%; }}
</style></head>
<body><h1>{0}</h1>
{1}
<script>
// Marks on the page whether every image decoded (read by the report test in headless Chromium).
window.addEventListener('load', () => {{
  const imgs = Array.from(document.images);
  const ok = imgs.filter(i => i.complete && i.naturalWidth > 0).length;
  document.body.setAttribute('data-images-ok', ok + '/' + imgs.length);
}});
</script>
</body></html>
)",
                     title, body);
}

void write_compare_report(const fs::path& dir, const nlohmann::json& summary,
                          const std::vector<ReportSource>& sources) {
  const fs::path plots = dir / "plots";
  fs::create_directories(plots);
  std::string body;
  body += fmt::format("<p>Case <code>{}</code>. Stress compressive positive.</p>\n",
                      summary.value("case", std::string("?")));

  // Gauge histories overlaid, one plot per gauge.
  if (!sources.empty()) {
    for (const auto& gauge : sources.front().record.names) {
      Plot p{fmt::format("Gauge {}", gauge), "time [us]", "stress [GPa]", {}, false, false};
      for (const auto& src : sources) {
        size_t g;
        try {
          g = src.record.gauge_index(gauge);
        } catch (const std::out_of_range&) {
          continue;
        }
        if (src.low && src.high) { // the envelope of the realizations, under their mean
          Series band = history_series(*src.low, g, "");
          band.y_high = history_series(*src.high, g, "").y;
          band.label = fmt::format("{} envelope of {} realizations", src.name, src.realizations);
          p.series.push_back(band);
        }
        p.series.push_back(history_series(
            src.record, g, src.low ? src.name + " (mean of the realizations)" : src.name));
      }
      render_plot(p, plots / ("history_" + gauge));
      body += html_figure(plots / ("history_" + gauge + ".png"), "Stress history at " + gauge);
    }
  }

  // Figures of merit per gauge and source.
  const auto src = ::sb::sources(summary);
  auto pointer_of = [](const std::string& source, const std::string& rest) {
    return source == "exact" ? "/exact/figures/" + rest : "/methods/" + source + "/" + rest;
  };
  // Which exact reference the figures are compared with, or why there is none.
  if (summary.contains("exact")) {
    const auto& e = summary["exact"];
    const std::string what = e.contains("unavailable") ? e["unavailable"].get<std::string>()
                                                       : e.value("what", std::string());
    if (!what.empty()) body += "<p><b>Exact reference:</b> " + what + ".</p>\n";
  }
  body += "<h2>Figures per gauge</h2>\n<table><tr><th>gauge</th><th>quantity</th>";
  for (const auto& s : src)
    body += "<th>" + s + "</th>";
  body += "</tr>\n";
  if (!src.empty()) {
    const nlohmann::json& first =
        summary[nlohmann::json::json_pointer(pointer_of(src.front(), "gauges"))];
    for (const auto& [g, unused] : first.items())
      for (const auto& q : compared_gauge_quantities()) {
        body += "<tr><td>" + g + "</td><td>" + q + "</td>";
        for (const auto& s : src)
          body += html_number(summary, pointer_of(s, "gauges/" + g + "/" + q),
                              pointer_of(s, "ensemble/gauges/" + g + "/" + q + "/ci95_half_width"));
        body += "</tr>\n";
      }
  }
  body += "</table>\n";

  // Differences.
  const nlohmann::json& d = summary.at("differences");
  body +=
      "<h2>Differences (a &minus; b, and % of b)</h2>\n<table><tr><th>gauge</th><th>quantity</th>"
      "<th>pair</th><th>a &minus; b</th><th>%</th></tr>\n";
  for (const auto& [g, qs] : d["gauges"].items())
    for (const auto& [q, pairs] : qs.items())
      for (const auto& [pair, unused] : pairs.items()) {
        const std::string base = "/differences/gauges/" + g + "/" + q + "/" + pair;
        body += "<tr><td>" + g + "</td><td>" + q + "</td><td>" + pair + "</td>" +
                html_number(summary, base + "/abs") +
                html_number(summary, base + "/pct", base + "/ci95_pct") + "</tr>\n";
      }
  body += "</table>\n";

  // Each inelastic body's laws in both methods (the material-point driver).
  if (summary.contains("material") && !summary["material"].empty()) {
    body += "<h2>Material points (uniaxial strain)</h2>\n<p>Each inelastic body's laws along "
            "uniaxial strain, loading and unloading: the continuum law at a point, the lattice law "
            "on blocks of the body's lattice (<code>shockbench material</code>).</p>\n";
    for (const auto& [name, m] : summary["material"].items()) {
      std::string caption =
          fmt::format("{} ({}), to strain {:.3g}", name, m.value("material", std::string("?")),
                      m.value("peak_strain", 0.0));
      if (m.contains("lattice_difference_from_continuum"))
        caption += fmt::format(": lattice - continuum {:.2f} % of the continuum's peak",
                               100 * m["lattice_difference_from_continuum"]["mean"].get<double>());
      body += html_figure(dir / m["plot"].get<std::string>(), caption);
    }
  }

  // Cost of each method.
  body += "<h2>Cost</h2>\n<table><tr><th>method</th><th>wall time [s]</th><th>steps</th>"
          "<th>dt</th></tr>\n";
  if (summary.contains("methods"))
    for (const auto& [m, unused] : summary["methods"].items())
      body += "<tr><td>" + m + "</td>" + html_number(summary, "/methods/" + m + "/wall_time_s") +
              html_number(summary, "/methods/" + m + "/steps") +
              html_number(summary, "/methods/" + m + "/dt_s") + "</tr>\n";
  body += "</table>\n";
  write_file_atomically(dir / "report.html", html_page("shockbench comparison", body));
}

} // namespace sb
