#include "workbench/analysis/sweep_analysis.hpp"

#include "workbench/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sb {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2)
    throw InputError("fit_line: needs at least two (x, y) points");
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx == 0) throw InputError("fit_line: all x values are equal");
  LineFit f;
  f.points = x.size();
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  if (x.size() > 2) {
    double rss = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      const double r = y[i] - (f.intercept + f.slope * x[i]);
      rss += r * r;
    }
    const double s2 = rss / (n - 2);
    f.slope_error = std::sqrt(s2 / sxx);
    double sum_x2 = 0;
    for (double xi : x)
      sum_x2 += xi * xi;
    f.intercept_error = std::sqrt(s2 * sum_x2 / (n * sxx));
  }
  return f;
}

LineFit convergence_order(const std::vector<double>& size, const std::vector<double>& error) {
  std::vector<double> lx, ly;
  for (size_t i = 0; i < size.size() && i < error.size(); ++i) {
    if (!(size[i] > 0) || !(error[i] > 0))
      throw InputError("convergence_order: sizes and errors must be positive");
    lx.push_back(std::log(size[i]));
    ly.push_back(std::log(error[i]));
  }
  return fit_line(lx, ly);
}

std::optional<double> cost_at_error(const std::vector<double>& wall_time,
                                    const std::vector<double>& error, double target) {
  std::vector<size_t> order(wall_time.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return wall_time[a] < wall_time[b]; });
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    if (error[i] > target) continue;
    if (k == 0) return wall_time[i];
    const size_t j = order[k - 1]; // cheaper run, above the target
    if (!(error[j] > 0) || !(error[i] > 0) || error[j] == error[i]) return wall_time[i];
    const double w =
        (std::log(target) - std::log(error[j])) / (std::log(error[i]) - std::log(error[j]));
    return std::exp(std::log(wall_time[j]) + w * (std::log(wall_time[i]) - std::log(wall_time[j])));
  }
  return std::nullopt;
}

} // namespace sb
