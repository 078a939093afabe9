// A Scene is everything a solver needs, resolved from a case file, its material cards and its
// geometry: bodies with materials and laws, impact, gauges, boundary conditions, method settings.
#pragma once

#include "workbench/geometry/mesh.hpp"
#include "workbench/input/continuum_settings.hpp"
#include "workbench/input/coupling_settings.hpp"
#include "workbench/input/lattice_settings.hpp"
#include "workbench/input/material.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sb {

struct Body {
  std::string name; // physical volume name in the .geo
  MaterialCard material;
  std::string elastic_set;   // key into material.elastic
  ElasticSet elastic;        // the chosen set
  std::string lattice_law;   // "elastic" | "brittle" | "hydro" | "hydro_rate"
  std::string continuum_law; // "elastic" | "eos_j2" | "rock" | "rock_rate"
  Vec3 initial_velocity{0, 0, 0};
  // Extent in the geometry (filled by load_scene from the mesh), m.
  double z_min = 0, z_max = 0;
  double lateral_extent = 0; // largest distance of a node from the z axis
  double volume = 0;         // m^3, of the mesh
};

struct GaugeSpec {
  std::string name;    // column name in gauges.csv
  std::string surface; // physical surface in the .geo
  double radius = 0;   // m, gauge disk radius around the plane's center
  GaugePlane plane;    // filled from the geometry
};

struct OutputSettings {
  double gauge_interval = 10e-9;  // s, at most 10 ns between gauge rows
  double snapshot_interval = 0.0; // s, 0 = no field snapshots
};

struct Scene {
  std::filesystem::path case_file;
  std::filesystem::path geometry;                    // .geo file
  std::map<std::string, double> geometry_parameters; // gmsh constants, in the .geo's units (mm)
  std::vector<Body> bodies;
  std::string flyer;          // body name of the flyer
  double impact_velocity = 0; // m/s along +z
  double end_time = 0;        // s
  std::vector<GaugeSpec> gauges;
  std::vector<std::string> roller_surfaces; // lateral faces with zero normal displacement
  LatticeSettings lattice;
  ContinuumSettings continuum;
  std::optional<CouplingSettings> coupling; // a [coupling] table: the handoff's regions
  OutputSettings output;
  std::vector<std::string> sweep_axes;     // sweep.vary: the study this case stands for
  std::filesystem::path experiment_gauges; // empty when the case gives no experiment
  std::string resolved_toml;               // the fully resolved case, written next to every result
  // Every file the scene was read from (case, .geo, material cards, experiment), for a reuse key
  // that changes when any of them does.
  std::vector<std::filesystem::path> input_files;

  const Body& body(const std::string& name) const;
  int body_index(const std::string& name) const;
};

} // namespace sb
