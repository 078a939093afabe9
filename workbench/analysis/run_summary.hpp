// Figures of merit of a gauge record, as summary.json holds them for every method.
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/output/gauge_record.hpp"

#include <nlohmann/json.hpp>

namespace sb {

/// Per gauge: arrival (50 % of peak), peak, plateau (flattest run), plateau_window (median over
/// 15-80 % of the flyer's round trip after the arrival, gauge_analysis.hpp), rise time, pulse
/// duration; and the wave speed
/// and Hugoniot point between consecutive gauges in the same material. Gauges whose signal never
/// rises get "signal": "none" instead of numbers (no NaN in the results).
nlohmann::json gauge_figures(const Scene& scene, const GaugeRecord& record);

} // namespace sb
