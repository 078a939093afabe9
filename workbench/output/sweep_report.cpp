#include "workbench/output/sweep_report.hpp"

#include "workbench/analysis/compare.hpp"
#include "workbench/analysis/sweep_analysis.hpp"
#include "workbench/base/error.hpp"
#include "workbench/base/text.hpp"
#include "workbench/input/units.hpp"
#include "workbench/output/gauge_record.hpp"
#include "workbench/output/plot.hpp"
#include "workbench/output/report.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace sb {
namespace {

// RFC 4180: a text field with a comma, a quote or a line break is quoted, its quotes doubled (the
// wave classifier's reasons hold commas).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The seed paper's estimate of the particle velocity behind the shock from the impact velocity
// (Zhang et al. 2017, used for Fig. 11).
constexpr double kParticleVelocityRatio = 0.67;

double si(const std::string& text) {
  return parse_quantity(text).value;
}

// Rows grouped by method and the values of every axis except `axis`.
std::map<std::string, std::vector<const nlohmann::json*>>
groups(const std::vector<nlohmann::json>& rows,
       const std::vector<std::pair<std::string, std::vector<std::string>>>& axes,
       const std::string& axis) {
  std::map<std::string, std::vector<const nlohmann::json*>> g;
  for (const auto& r : rows) {
    std::string label = r["method"].get<std::string>();
    for (const auto& [k, v] : axes)
      if (k != axis) label += " " + k + "=" + r[k].get<std::string>();
    g[label].push_back(&r);
  }
  for (auto& [label, list] : g)
    std::sort(list.begin(), list.end(), [&](const nlohmann::json* a, const nlohmann::json* b) {
      return si((*a)[axis].get<std::string>()) < si((*b)[axis].get<std::string>());
    });
  return g;
}

nlohmann::json fit_json(const LineFit& f) {
  return {{"C0_m_per_s", f.intercept},
          {"s", f.slope},
          {"C0_error_m_per_s", f.intercept_error},
          {"s_error", f.slope_error},
          {"points", f.points}};
}

nlohmann::json
hugoniot_study(const std::vector<nlohmann::json>& rows,
               const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  nlohmann::json study = nlohmann::json::object();
  for (const auto& [label, list] : groups(rows, axes, "impact.velocity")) {
    nlohmann::json g;
    std::vector<double> up, Us;
    for (const auto* r : list) {
      nlohmann::json p;
      const double vi = si((*r)["impact.velocity"].get<std::string>());
      p["impact_velocity_m_per_s"] = vi;
      p["particle_velocity_estimate_m_per_s"] = kParticleVelocityRatio * vi;
      if (auto v = number_at(*r, "gauge1.peak_Pa")) p["strength_Sx_Pa"] = *v;
      for (const char* q : {"Us_m_per_s", "up_m_per_s", "stress_Pa"})
        if (auto v = number_at(*r, std::string("hugoniot.") + q)) p[q] = *v;
      // Only a steady wave's (Us, up) is a Hugoniot point; the others are listed and dropped.
      p["wave"] = r->value("hugoniot.wave", std::string("unknown"));
      p["steady"] = p["wave"] == "steady";
      if (p.contains("Us_m_per_s") && p.contains("up_m_per_s")) {
        if (p["steady"]) {
          Us.push_back(p["Us_m_per_s"]);
          up.push_back(p["up_m_per_s"]);
        } else {
          g["dropped"].push_back(
              {{"impact_velocity_m_per_s", vi},
               {"why", fmt::format("{} wave: {}", p["wave"].get<std::string>(),
                                   r->value("hugoniot.wave_why", std::string("not classified")))}});
        }
      }
      g["points"].push_back(p);
    }
    if (up.size() >= 2) {
      try {
        g["fit"] = fit_json(fit_line(up, Us));
      } catch (const InputError& e) {
        g["fit"] = {{"unavailable", e.what()}};
      }
    } else {
      g["fit"] = {{"unavailable", fmt::format("{} steady point(s): a fit needs 2", up.size())}};
    }
    study[label] = g;
  }
  return study;
}

// The errors a resolution study reads from each row: columns "<gauge>.<metric>" or "<metric>".
const std::vector<std::string> kResolutionMetrics = {"history_error", "plateau_error",
                                                     "arrival_error", "wave_speed_error"};

nlohmann::json
resolution_study(const std::vector<nlohmann::json>& rows,
                 const std::vector<std::pair<std::string, std::vector<std::string>>>& axes,
                 const std::string& axis) {
  nlohmann::json study = nlohmann::json::object();
  for (const auto& [label, list] : groups(rows, axes, axis)) {
    nlohmann::json g;
    struct Series {
      std::vector<double> size, error, wall;
    };
    std::map<std::string, Series> series;
    for (const auto* r : list) {
      nlohmann::json p;
      p["size_m"] = si((*r)[axis].get<std::string>());
      for (const char* q : {"wall_time_s", "max_rss_MiB", "gauge2.peak_Pa", "gauge2.plateau_Pa"})
        if (auto v = number_at(*r, q)) p[q] = *v;
      // A run's errors: the mean over its gauges of the relative L2 history error, of |plateau
      // error| and of |arrival error|, and |wave speed error| (figure_error.hpp).
      for (const std::string& metric : kResolutionMetrics) {
        double sum = 0;
        int n = 0;
        for (const auto& [k, v] : r->items())
          if ((k == metric || ends_with(k, "." + metric)) && v.is_number()) {
            sum += std::abs(v.get<double>());
            ++n;
          }
        if (!n) continue;
        p[metric] = sum / n;
        if (p.contains("wall_time_s")) {
          series[metric].size.push_back(p["size_m"]);
          series[metric].error.push_back(sum / n);
          series[metric].wall.push_back(p["wall_time_s"]);
        }
      }
      g["points"].push_back(p);
    }
    for (const auto& [metric, s] : series) {
      if (s.size.size() < 2) continue;
      nlohmann::json& m = metric == "history_error" ? g : g[metric];
      try {
        const LineFit f = convergence_order(s.size, s.error);
        m["observed_order"] = f.slope;
        m["observed_order_error"] = f.slope_error;
      } catch (const InputError&) {
      }
      for (double target : {0.01, 0.02, 0.05}) {
        const auto c = cost_at_error(s.wall, s.error, target);
        m["wall_time_at_error"][fmt::format("{:g}%", target * 100)] =
            c ? nlohmann::json(*c) : nlohmann::json("not reached");
      }
    }
    study[label] = g;
  }
  return study;
}

// Every run's gauge histories overlaid, one plot per gauge: the paper's waveform figures
// (Fig. 6, 7, 9, 10) are sweeps seen this way.
std::string histories_section(const std::filesystem::path& dir, const nlohmann::json& summary) {
  constexpr size_t max_runs = 16; // beyond that an overlay is unreadable
  const auto& rows = summary["rows"];
  if (rows.empty() || rows.size() > max_runs) return "";
  std::map<std::string, Plot> plots;
  // The exact layered history of the first run, for reference (where its scene has one).
  const auto exact_file = dir / "runs" / rows[0]["run"].get<std::string>() / "exact" / "gauges.csv";
  if (std::filesystem::exists(exact_file)) {
    const GaugeRecord rec = read_gauge_csv(exact_file);
    for (size_t g = 0; g < rec.names.size(); ++g) {
      plots[rec.names[g]].series.push_back(history_series(rec, g, "exact (1D, first run)"));
    }
  }
  for (const auto& r : rows) {
    const auto file =
        dir / "runs" / r["run"].get<std::string>() / r["method"].get<std::string>() / "gauges.csv";
    if (!std::filesystem::exists(file)) continue;
    const GaugeRecord rec = read_gauge_csv(file);
    std::string label = r["method"].get<std::string>();
    for (const auto& [k, v] : summary["axes"].items()) {
      const std::string first = k.substr(0, k.find('+')); // a linked axis is named by its first key
      label += " " + first.substr(first.rfind('.') + 1) + "=" + r[k].get<std::string>();
    }
    for (size_t g = 0; g < rec.names.size(); ++g) {
      auto& p = plots[rec.names[g]];
      p.title = "Gauge " + rec.names[g];
      p.xlabel = "time [us]";
      p.ylabel = "stress [GPa]";
      p.series.push_back(history_series(rec, g, label));
    }
  }
  std::string body = plots.empty() ? "" : "<h2>Gauge histories</h2>\n";
  for (const auto& [g, p] : plots) {
    render_plot(p, dir / "plots" / ("histories_" + g));
    body += html_figure(dir / "plots" / ("histories_" + g + ".png"), "Stress history at " + g);
  }
  return body;
}

} // namespace

nlohmann::json
sweep_studies(const std::vector<nlohmann::json>& rows,
              const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  nlohmann::json s = nlohmann::json::object();
  for (const auto& [k, v] : axes) {
    if (k == "impact.velocity") s["hugoniot"] = hugoniot_study(rows, axes);
    if (k.find("lattice.particle_size") != std::string::npos ||
        k.find("continuum.mesh_size") != std::string::npos)
      s["resolution"] = resolution_study(rows, axes, k);
  }
  return s;
}

std::string sweep_table(const nlohmann::json& summary) {
  std::string out;
  std::vector<std::string> keys;
  for (const auto& [k, v] : summary["axes"].items())
    keys.push_back(k);
  for (const auto& k : keys)
    out += fmt::format("{:>24}", k);
  out += fmt::format(" {:>10} {:>10} {:>12} {:>12} {:>12} {:>10} {:>10} {:>10}\n", "method",
                     "wall [s]", "g1 peak GPa", "g2 peak GPa", "Us [m/s]", "L2 err g2", "plat g2 %",
                     "arr g2 %");
  for (const auto& r : summary["rows"]) {
    for (const auto& k : keys)
      out += fmt::format("{:>24}", r[k].get<std::string>());
    auto f = [&](const char* key, double scale, const char* fmt_) {
      return r.contains(key) && r[key].is_number()
                 ? fmt::format(fmt::runtime(fmt_), r[key].get<double>() * scale)
                 : std::string("-");
    };
    out += fmt::format(
        " {:>10} {:>10} {:>12} {:>12} {:>12} {:>10} {:>10} {:>10}\n",
        r["method"].get<std::string>(), f("wall_time_s", 1, "{:.2f}"),
        f("gauge1.peak_Pa", 1e-9, "{:.4f}"), f("gauge2.peak_Pa", 1e-9, "{:.4f}"),
        f("hugoniot.Us_m_per_s", 1, "{:.1f}"), f("gauge2.history_error", 1, "{:.4f}"),
        f("gauge2.plateau_error", 100, "{:+.2f}"), f("gauge2.arrival_error", 100, "{:+.2f}"));
  }
  // Run time against error, per group: the wall time at which each error falls to 1 / 2 / 5 %.
  if (summary.contains("studies") && summary["studies"].contains("resolution"))
    for (const auto& [label, g] : summary["studies"]["resolution"].items())
      for (const char* metric : {"plateau_error", "arrival_error", "wave_speed_error"}) {
        if (!g.contains(metric) || !g[metric].contains("wall_time_at_error")) continue;
        std::string cells;
        for (const auto& [target, wall] : g[metric]["wall_time_at_error"].items())
          cells += fmt::format("  {}: {}", target,
                               wall.is_number() ? fmt::format("{:.2f} s", wall.get<double>())
                                                : wall.get<std::string>());
        out += fmt::format("{} {}: order {:.2f};{}\n", label, metric,
                           g[metric].value("observed_order", 0.0), cells);
      }
  return out;
}

void write_sweep_report(const std::filesystem::path& dir, const nlohmann::json& summary) {
  const auto plots = dir / "plots";
  std::filesystem::create_directories(plots);
  std::string body = fmt::format("<p>Case <code>{}</code>; {} runs.</p>\n",
                                 summary.value("case", std::string("?")), summary["rows"].size());
  const auto& studies = summary["studies"];
  if (studies.contains("hugoniot")) {
    Plot usup{"Hugoniot", "particle velocity up [m/s]", "shock speed Us [m/s]", {}, false, false};
    Plot sup{"Hugoniot (stress)", "particle velocity up [m/s]", "stress [GPa]", {}, false, false};
    Plot sx{"Strength vs particle velocity (v_p = 0.67 v_i)",
            "v_p [m/s]",
            "S_x = gauge-1 peak [GPa]",
            {},
            false,
            false};
    body += "<h2>Hugoniot</h2>\n<table><tr><th>group</th><th>C0</th><th>s</th><th>&plusmn;C0</th>"
            "<th>&plusmn;s</th></tr>\n";
    std::string dropped;
    double up_max = 0;
    for (const auto& [label, g] : studies["hugoniot"].items())
      for (const auto& p : g["points"])
        if (p.contains("up_m_per_s")) up_max = std::max(up_max, p["up_m_per_s"].get<double>());
    if (studies.contains("hugoniot_card") && up_max > 0) {
      const auto& c = studies["hugoniot_card"];
      const double C0 = c["C0_m_per_s"].get<double>(), s1 = c["s"].get<double>();
      Series card{
          fmt::format("card: {} Us = {:.0f} + {:.3f} up", c["material"].get<std::string>(), C0, s1),
          {0.0, 1.1 * up_max},
          {C0, C0 + s1 * 1.1 * up_max},
          "lines dt 2"};
      usup.series.push_back(card);
      body += fmt::format("<p>Card Hugoniot of the layer {} ({}): Us = {:.0f} m/s + {:.3f} up "
                          "({}).</p>\n",
                          c["layer"].get<std::string>(), c["material"].get<std::string>(), C0, s1,
                          c["source"].get<std::string>());
    }
    for (const auto& [label, g] : studies["hugoniot"].items()) {
      // Steady points filled, dropped ones (ramp, two waves) hollow.
      Series a{label + " (steady)", {}, {}, "points pt 7"}, b = a, c{label, {}, {}, "linespoints"};
      Series ha{label + " (not steady: dropped)", {}, {}, "points pt 6"}, hb = ha;
      for (const auto& p : g["points"]) {
        if (p.contains("Us_m_per_s")) {
          const bool steady = p.value("steady", false);
          (steady ? a : ha).x.push_back(p["up_m_per_s"]);
          (steady ? a : ha).y.push_back(p["Us_m_per_s"]);
          (steady ? b : hb).x.push_back(p["up_m_per_s"]);
          (steady ? b : hb).y.push_back(p["stress_Pa"].get<double>() * 1e-9);
        }
        if (p.contains("strength_Sx_Pa")) {
          c.x.push_back(p["particle_velocity_estimate_m_per_s"]);
          c.y.push_back(p["strength_Sx_Pa"].get<double>() * 1e-9);
        }
      }
      for (auto* series : {&a, &ha})
        if (!series->x.empty()) usup.series.push_back(*series);
      for (auto* series : {&b, &hb})
        if (!series->x.empty()) sup.series.push_back(*series);
      sx.series.push_back(c);
      if (g.contains("dropped"))
        for (const auto& d : g["dropped"])
          dropped +=
              fmt::format("<li>{}: {:.0f} m/s: {}</li>\n", label,
                          d["impact_velocity_m_per_s"].get<double>(), d["why"].get<std::string>());
      const std::string base = "/studies/hugoniot/" + label + "/fit/";
      body += "<tr><td>" + label + "</td>" + html_number(summary, base + "C0_m_per_s") +
              html_number(summary, base + "s") + html_number(summary, base + "C0_error_m_per_s") +
              html_number(summary, base + "s_error") + "</tr>\n";
    }
    body += "</table>\n";
    if (!dropped.empty())
      body +=
          "<p>Points left out of the fit (not a steady shock):</p>\n<ul>\n" + dropped + "</ul>\n";
    render_plot(usup, plots / "hugoniot_us_up");
    render_plot(sup, plots / "hugoniot_sigma_up");
    render_plot(sx, plots / "strength_vs_vp");
    body += html_figure(plots / "hugoniot_us_up.png", "Us-up");
    body += html_figure(plots / "hugoniot_sigma_up.png", "sigma-up");
    body += html_figure(plots / "strength_vs_vp.png", "Strength S_x against v_p");
  }
  if (studies.contains("resolution")) {
    Plot ev{"Error against resolution",
            "particle / mesh size [mm]",
            "relative L2 history error",
            {},
            true,
            true};
    Plot te{"Run time against error", "relative L2 history error", "wall time [s]", {}, true, true};
    body += "<h2>Resolution</h2>\n<table><tr><th>group</th><th>observed order</th>"
            "<th>wall at 1%</th><th>wall at 2%</th><th>wall at 5%</th></tr>\n";
    for (const auto& [label, g] : studies["resolution"].items()) {
      Series a{label, {}, {}, "linespoints"}, b = a;
      for (const auto& p : g["points"])
        if (p.contains("history_error")) {
          a.x.push_back(p["size_m"].get<double>() * 1e3);
          a.y.push_back(p["history_error"]);
          if (p.contains("wall_time_s")) {
            b.x.push_back(p["history_error"]);
            b.y.push_back(p["wall_time_s"]);
          }
        }
      ev.series.push_back(a);
      te.series.push_back(b);
      const std::string base = "/studies/resolution/" + label + "/";
      body += "<tr><td>" + label + "</td>" + html_number(summary, base + "observed_order") +
              html_number(summary, base + "wall_time_at_error/1%") +
              html_number(summary, base + "wall_time_at_error/2%") +
              html_number(summary, base + "wall_time_at_error/5%") + "</tr>\n";
    }
    body += "</table>\n";
    render_plot(ev, plots / "error_vs_size");
    render_plot(te, plots / "time_vs_error");
    body += html_figure(plots / "error_vs_size.png", "Error against resolution");
    body += html_figure(plots / "time_vs_error.png", "Run time against error");
    // The figures' errors converge at the scheme's order (a history's L2 error of a jump does
    // not): the Pareto plot of wall time against the plateau and arrival errors.
    Plot pareto{"Run time against the plateau and arrival errors (mean |error| over the gauges)",
                "relative error",
                "wall time [s]",
                {},
                true,
                true};
    body += "<table><tr><th>group</th><th>error</th><th>observed order</th><th>wall at 1%</th>"
            "<th>wall at 2%</th><th>wall at 5%</th></tr>\n";
    for (const auto& [label, g] : studies["resolution"].items())
      for (const char* metric : {"plateau_error", "arrival_error", "wave_speed_error"}) {
        Series s{label + ", " + metric, {}, {}, "linespoints"};
        for (const auto& p : g["points"])
          if (p.contains(metric) && p.contains("wall_time_s") && p[metric].get<double>() > 0) {
            s.x.push_back(p[metric]);
            s.y.push_back(p["wall_time_s"]);
          }
        if (std::string(metric) != "wave_speed_error" && !s.x.empty()) pareto.series.push_back(s);
        if (!g.contains(metric)) continue;
        const std::string base = "/studies/resolution/" + label + "/" + metric + "/";
        body += "<tr><td>" + label + "</td><td>" + metric + "</td>" +
                html_number(summary, base + "observed_order") +
                html_number(summary, base + "wall_time_at_error/1%") +
                html_number(summary, base + "wall_time_at_error/2%") +
                html_number(summary, base + "wall_time_at_error/5%") + "</tr>\n";
      }
    body += "</table>\n";
    if (!pareto.series.empty()) {
      render_plot(pareto, plots / "time_vs_figure_error");
      body += html_figure(plots / "time_vs_figure_error.png", "Run time against figure error");
    }
  }
  body += histories_section(dir, summary);
  write_file_atomically(dir / "report.html", html_page("shockbench sweep", body));
}

std::string sweep_csv(const std::vector<nlohmann::json>& rows) {
  std::vector<std::string> cols;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.items())
      if (std::find(cols.begin(), cols.end(), k) == cols.end()) cols.push_back(k);
  std::string s;
  for (size_t i = 0; i < cols.size(); ++i)
    s += (i ? "," : "") + cols[i];
  s += "\n";
  for (const auto& r : rows) {
    for (size_t i = 0; i < cols.size(); ++i) {
      if (i) s += ",";
      if (!r.contains(cols[i])) continue;
      const auto& v = r[cols[i]];
      s += v.is_string() ? csv_field(v.get<std::string>()) : v.dump();
    }
    s += "\n";
  }
  return s;
}

} // namespace sb
