// Error of a gauge history against a reference history (normally the exact layered solution):
// relative L2 over the reference's time span, the method's signal interpolated linearly.
#pragma once

#include "workbench/output/gauge_record.hpp"

#include <map>
#include <string>
#include <vector>

namespace sb {

/// sqrt( sum (s(t_k) - r_k)^2 ) / sqrt( sum r_k^2 ) over the reference samples t_k (uniform in
/// time, so sums stand for integrals) that lie inside the signal's time range. Throws InputError
/// when the ranges do not overlap or the reference is zero.
double relative_l2_error(const std::vector<double>& time, const std::vector<double>& signal,
                         const std::vector<double>& ref_time, const std::vector<double>& ref);

/// relative_l2_error of every gauge of `exact` that `record` also has, by gauge name. A gauge the
/// record lacks, or one without overlap, gets no entry (no figure rather than a made-up one).
std::map<std::string, double> history_errors(const GaugeRecord& exact, const GaugeRecord& record);

} // namespace sb
