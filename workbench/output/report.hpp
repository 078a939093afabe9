// report.html: a self-contained page (images embedded as data URIs, no network) that shows how the
// methods differ from each other, from the exact solution and from experiment. Every number in a
// table carries data-key (a JSON pointer into summary.json) and data-value, so a test can check
// that the page shows exactly what summary.json holds.
#pragma once

#include "workbench/output/gauge_record.hpp"
#include "workbench/output/plot.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sb {

struct ReportSource {
  std::string name;               // "exact", "lattice", "continuum", "experiment"
  GaugeRecord record;             // for an ensemble: the mean history
  std::optional<GaugeRecord> low; // for an ensemble: the envelope (min and max over the runs)
  std::optional<GaugeRecord> high;
  int realizations = 1;
};

/// Plots (PNG + SVG under dir/plots/) and dir/report.html for one scene run by several methods.
/// `summary` is summary.json with its "differences" (compare.hpp) filled in.
void write_compare_report(const std::filesystem::path& dir, const nlohmann::json& summary,
                          const std::vector<ReportSource>& sources);

/// A figure section: the PNG embedded, the SVG linked beside it.
std::string html_figure(const std::filesystem::path& png, const std::string& caption);

/// <td> for a number at `pointer` in summary.json, shown in the unit its key ends with; with a
/// `ci_pointer` that exists (an ensemble's 95 % CI half-width) the cell shows "value +-
/// half-width".
std::string html_number(const nlohmann::json& summary, const std::string& pointer,
                        const std::string& ci_pointer = "");

/// The page frame around `body`.
std::string html_page(const std::string& title, const std::string& body);

/// One gauge of a record as a plot series: time in us, stress in GPa.
Series history_series(const GaugeRecord& record, size_t gauge, const std::string& label);

std::string base64_encode(const std::string& bytes);

} // namespace sb
