// Errors of a run's figures against the exact reference's, reduced the same way (gauge_figures on
// both histories): the plateau and the 50 % arrival per gauge and the wave speed between the
// gauges. Unlike the L2 history error, which a history with a jump makes fall like h^(1/2), these
// converge at the scheme's own order (first for a step), so run time against error can be read at
// 1 %.
#pragma once

#include <nlohmann/json.hpp>

namespace sb {

/// {"<gauge>": {"plateau": e, "arrival": e}, ..., "between_gauges": {"wave_speed": e}} (plateau:
/// the window plateau, plateau_window_Pa, the lattice accuracy tables' figure): signed
/// relative errors (run - exact) / exact, from two gauge_figures() objects; a figure that either
/// side lacks is left out.
nlohmann::json figure_errors(const nlohmann::json& exact_figures, const nlohmann::json& figures);

} // namespace sb
