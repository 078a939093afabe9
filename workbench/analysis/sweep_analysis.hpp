// What a sweep's table is for: Hugoniot fits, convergence orders, cost at a given error.
#pragma once

#include <optional>
#include <vector>

namespace sb {

/// Least-squares line y = a + b x with the standard errors of a and b (from the residual
/// variance; zero with two points, none with fewer).
struct LineFit {
  double intercept = 0, slope = 0;
  double intercept_error = 0, slope_error = 0;
  std::size_t points = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// Observed order p of error ~ C size^p: the slope of log(error) against log(size).
LineFit convergence_order(const std::vector<double>& size, const std::vector<double>& error);

/// Wall time at which a method's error first drops to `target`, interpolated log-log between the
/// two runs that bracket it (runs sorted by cost). None when no run reaches the target.
std::optional<double> cost_at_error(const std::vector<double>& wall_time,
                                    const std::vector<double>& error, double target);

} // namespace sb
