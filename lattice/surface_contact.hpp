// Penalty contact between bodies that are not bonded to each other (the flyer and the
// specimen): every surface particle of one bonded component against the boundary triangles of
// the others, node-to-face, so that contact starts when the geometric surfaces meet (the
// scene's gap / v) whatever the particle spacing. Bonded particles whose bond broke are handled
// by the bond itself (a zero-strength contact, spring_response.hpp).
//
// A slave particle p and a master face f (vertices a, b, c, current outward unit normal n) are
// in contact when the projection of x_p falls inside f and the gap g = (x_p - x_a).n is
// negative but deeper than -depth; the penalty force -k g n acts on p and its reaction is shared
// by a, b, c by the barycentric weights of the projection, energy 1/2 k g^2. Only faces facing
// the slave (n_p . n_f < -0.3 with n_p the particle's outward surface normal) are considered, so a
// flyer rim particle is not caught by the specimen's lateral faces. Both sides are slaves in
// turn (symmetric), each with half the pair stiffness k = factor x min(K_slave, mean K of the
// face's vertices), where K_p = sum over p's bonds of k_n (n_b . n_p)^2 is how stiffly a surface
// particle is held to its own body along its outward normal. With factor 1 a flush contact is
// as stiff as the bonds behind it: the contact layer is like one more layer of the body, so it
// neither ramps the impact (a contact of one bond's k_n, about K/6, took ~1.2 us to rise on the
// wide confined bar at d = 1 mm) nor shortens the stable step much (the surface particle's row,
// which misses half the bulk's bonds, gains about K).
//
// Contact is continuous in time: a slave starts a contact only within entry = d/4 of the
// surface and keeps it on faces whose gap differs from its last one by less than that.
//
// Candidates (slave, face) come from a cell list over the faces' bounding boxes grown by
// depth + skin, rebuilt when a surface particle has moved more than skin / 2 since the last
// build (skin = d / 4, depth = d); between rebuilds no other pair can come into contact.
#pragma once

#include "lattice/lattice.hpp"

#include <cstdint>
#include <vector>

namespace sb::lattice {

class SurfaceContact {
public:
  SurfaceContact(const Lattice& lattice, double stiffness_factor);

  /// True when at least two bonded components have surfaces (else the contact does nothing).
  bool enabled() const { return enabled_; }
  /// Rebuilds the candidate list if needed (or when `force` is set); true when it rebuilt. The
  /// faces and slaves are scanned on `threads`; candidates and bounds are merged in slave order
  /// (the same list and bound for any thread count).
  bool update(const double* u, bool force = false, int threads = 1);
  /// Adds the penalty forces; returns the number of active contacts. The search runs on
  /// `threads`; the forces are added in slave order (the same sums for any thread count).
  std::size_t add_forces(const double* u, double* force, int threads = 1);
  /// Penalty energy of the active contacts, J.
  double energy(const double* u) const;
  /// Component `axis` of the total contact force on the particles of bonded component
  /// `component`, N, from the contacts of the last add_forces (each slave's force and its
  /// face's reaction, in slave order).
  double force_on(int component, int axis) const;
  /// Gershgorin row sums of the contact stiffness, N/m, 3 rows per surface particle (indexed by
  /// surface_row()), valid until the next rebuild (each slave touches at most one face at a
  /// time; see add_to_bound).
  const std::vector<double>& stiffness_bound() const { return bound_; }
  /// Per particle its row block in the bounds (-1: not on the surface, no contact rows). The
  /// contact's per-particle scratch is kept for the surface alone (a few per cent of a lattice).
  const std::vector<int>& surface_row() const { return surface_row_; }

  /// Row sums (N/m, as stiffness_bound) of the contact when every surface particle is in contact
  /// at once, as slave and as a face vertex (twice one pair's stiffness): what the contact adds to
  /// the stable-step bound once the bodies meet, for the step estimate before a run.
  std::vector<double> flush_bound() const;

  std::size_t rebuilds() const { return rebuilds_; }
  double depth() const { return depth_; }
  double skin() const { return skin_; }

private:
  struct Hit {
    int face = -1;
    double g = 0;
    double w[3] = {0, 0, 0};
    double n[3] = {0, 0, 0};
  };
  /// A face's entry in the cell list: what the slaves' scan reads of it, stored in cell order so
  /// that a scan walks its cells' faces contiguously (component, cell, then face index).
  struct CellFace {
    int component = 0, face = -1;
    std::uint64_t cell = 0;
    double lo[3], hi[3]; // the face's bounding box grown by depth + skin
    bool operator<(const CellFace& o) const {
      if (component != o.component) return component < o.component;
      if (cell != o.cell) return cell < o.cell;
      return face < o.face;
    }
  };
  bool find_contact(const double* u, std::size_t slave, Hit& hit) const;
  bool test_face(const double* u, const double* x, int face, double last_gap, bool was_in_contact,
                 Hit& hit, double& jump) const;
  /// What one thread's share of the slaves found in a rebuild: per slave (in order) its
  /// candidate faces, its own bound rows and the rows it gives the face vertices it may touch.
  struct SlaveScan {
    std::vector<int> faces, face_end;      // candidates; end of each slave's run
    std::vector<int> vertex, vertex_end;   // touched vertices (surface index); end of each run
    std::vector<double> vertex_rows, rows; // 3 per touched vertex; 3 per slave
    std::vector<double> scratch_rows;      // 3 per surface particle: one slave's rows per vertex
    std::vector<int> mark;                 // per surface particle: the slave that last touched it
  };
  /// Does the box [lo, hi] meet the (grown) box of a component other than `own`?
  bool near_other(const double* lo, const double* hi, int own) const;
  /// The cell entries (into cell_faces_, unsorted) of the faces near another component; returns
  /// the largest half-extent of their grown boxes.
  double scan_faces(const double* u, double grow);
  /// Scans slaves [s0, s1) against the cell list into `scan`.
  void scan_slaves(const double* u, std::size_t s0, std::size_t s1, SlaveScan& scan) const;
  /// Adds what slave s touching face f could contribute to the bound (slave_rows, and the
  /// vertices' rows in scan); false when it cannot touch f before the next rebuild (then f is no
  /// candidate).
  bool add_to_bound(std::size_t slave, int face, const double* x, const double* u,
                    double* slave_rows, SlaveScan& scan) const;
  double pair_stiffness(std::size_t slave, int face) const;

  const Lattice& L_;
  bool enabled_ = false;
  double factor_ = 1, depth_ = 0, skin_ = 0, entry_ = 0;
  std::vector<double> last_gap_; // per slave: gap of its contact at the last add_forces (0: none)
  std::vector<int> last_face_;   // per slave: its face then (-1: none)
  std::vector<Hit> hits_;        // per slave: this add_forces' contact (face -1: none)
  std::vector<int> slave_;       // surface particles
  std::vector<double> slave_normal_; // outward, 3 per slave
  std::vector<int> face_component_;
  std::vector<int> surface_row_;   // per particle, -1 off the surface
  std::vector<double> normal_k_;   // per surface particle: sum k_n (n_b . n_p)^2 of its bonds
  std::vector<double> u_at_build_; // 3 per slave
  // Candidate list, CSR over slaves.
  std::vector<int> cand_row_, cand_face_;
  // Cell list (kept to avoid allocating in the time loop): the faces in cell order, their cells'
  // keys alone for the search, and per component its range of both.
  std::vector<CellFace> cell_faces_;
  std::vector<std::uint64_t> cell_keys_;
  std::vector<int> component_cells_;      // component c's entries: [c], [c + 1])
  std::vector<double> comp_lo_, comp_hi_; // grown bounding boxes of the components
  std::vector<double> bound_;             // 3 rows per surface particle
  std::vector<SlaveScan> scans_;          // one per thread of the last rebuild
  std::size_t rebuilds_ = 0;
  double cell_size_ = 0;
};

} // namespace sb::lattice
