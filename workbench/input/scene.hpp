// A Scene is everything a solver needs, resolved from a case file, its material cards and its
// geometry: bodies with materials and laws, impact, gauges, boundary conditions, method settings.
#pragma once

#include "workbench/geometry/mesh.hpp"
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

struct LatticeSettings {
  double particle_size = 1e-3;             // m
  std::string alpha_mode = "relaxed";      // "local" | "global" | "relaxed" (as the schema)
  std::string shear_form = "conservative"; // "conservative" | "paper"
  std::string gauge_kind = "slab";         // "slab" | "plane" | "virial" (bond_gauge.hpp)
  double dt_safety = 0.5;
  double porosity = 0.0;
  long seed = 1;        // porosity's random draws
  long realization = 1; // which lattice of this size (mesh_realization.hpp); 0 = gmsh's mesh
  std::vector<std::string> porous_bodies; // empty: every body but the flyer
  double damping = 0.0;                   // 1/s, mass-proportional; 0 = none
  double contact_stiffness_factor = 2.0;  // x K_p (surface_contact.hpp), as the schema
};

/// Mean bond length of a lattice of particle size d, over d: the tet edges of gmsh's Delaunay
/// meshes (measured 1.26 - 1.31 d on the shipped geometries at d = 1 mm, 1.32 d at 0.5 mm; `check`
/// prints the scene's own).
constexpr double kMeanBondLengthPerParticleSize = 1.28;
/// The mean bond length of a lattice of particle size d (continuum.bond_length's default).
inline double mean_bond_length(double particle_size) {
  return kMeanBondLengthPerParticleSize * particle_size;
}

struct ContinuumSettings {
  double mesh_size = 1e-3; // m
  /// m: the cards' raw lattice deformations over it are the brittle / rock laws' strains
  /// (continuum.bond_length; by default the lattice's mean bond length, 1.28 x particle size).
  double bond_length = mean_bond_length(1e-3);
  int degree = 1;
  double cfl = 0.9; // as the schema (case_schema.cpp), which every case file goes through
  double viscosity_linear = 0.06;
  double viscosity_quadratic = 1.5;
  bool viscosity = true;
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
