// The exact references of a Scene, chosen by the bodies' continuum laws (the physics a closed form
// exists for; a lattice law that is not the counterpart of its body's continuum law is warned about
// by `check`, workbench/input/law_pairs.hpp):
//   - every body elastic (or brittle: elastic until it breaks): the bodies stacked along z as
//     elastic layers (uniaxial strain), the layered 1D history at every gauge until it stops
//     holding (contact opens or, without rollers, the lateral release arrives);
//   - elastic and eos_j2 bodies, at least one eos_j2: the elastic-plastic shock impedance match
//     (workbench/reference/elastic_plastic_match.hpp) at the gauges in the first target material,
//     with the elastic precursor, the plastic shock and the plateau until the first release can
//     arrive;
//   - a `rock` body that follows the card's Hugoniot (lattice.hugoniot_stress) takes the same
//     match on that Hugoniot (kind "hugoniot_shock") where one shock from rest reaches the state
//     (U >= c_L) and the state lies below the key's stress; otherwise none, saying which;
//   - other rock damage or rate laws (rock, rock_rate): none; kind = "none" and `why` says so.
// The layers (and the acoustic shock match) are filled in every case: the stability map's speed
// bound and `check` use them.
#pragma once

#include "workbench/input/scene.hpp"
#include "workbench/output/gauge_record.hpp"
#include "workbench/reference/elastic_plastic_match.hpp"
#include "workbench/reference/impedance.hpp"
#include "workbench/reference/layered_history.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sb {

/// Wavefronts the scene's exact reference traces at most (about a second); a longer history is
/// cut where the budget ends and valid_until says so.
constexpr std::size_t kReferenceFrontBudget = 2000000;

struct GaugeExpectation {
  std::string name;
  double z = 0;              // m, lab frame
  double arrival_time = 0;   // s, lab time (impact at impact_time)
  double plateau_stress = 0; // Pa, behind the first front
  double plateau_until = 0;  // s, lab time of the next front
};

struct SceneReference {
  std::string kind; // "layered_elastic" | "elastic_plastic_shock" | "hugoniot_shock" | "none"
  std::string why;  // what the reference is, or why there is none
  bool available() const { return kind != "none"; }
  /// The mean stress over the flyer's impact face from the impact until the flyer's back release
  /// returns to it (its round trip), Pa: the matched state, the plastic one where the target
  /// takes two waves (both leave the face at once). 0 when the reference is not available or the
  /// scene is not confined (then the release from the face's rim starts at the impact).
  double impact_face_stress() const {
    if (!available() || !confined) return 0;
    return elastic_plastic ? elastic_plastic->target.stress : history.impact_stress;
  }
  std::optional<ElasticPlasticImpact> elastic_plastic;
  std::vector<std::string> layer_bodies; // flyer first, then the bodies it meets along +z
  std::vector<ElasticLayer> layers;
  double impact_time = 0; // s: gap / v (the flyer starts at rest relative to its gap)
  double valid_until = 0; // s, lab time up to which `record` is exact
  std::string valid_until_reason;
  double lateral_release_time = 0; // s, lab; +inf with rollers on the lateral faces
  bool confined = false;           // rollers on the lateral faces: uniaxial strain throughout
  LayeredHistory history;          // in time since impact
  std::vector<GaugeExpectation> gauges;
  GaugeRecord record;              // lab time, 0 .. min(end, valid_until), gauge names of the scene
  std::optional<ShockMatch> shock; // flyer -> first target layer (acoustic where no [eos])
};

/// Needs the body extents and gauge planes that load_scene fills from the geometry.
SceneReference scene_reference(const Scene& scene, double dt_out);

} // namespace sb
