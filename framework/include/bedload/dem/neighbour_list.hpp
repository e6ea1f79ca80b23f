// Verlet neighbour list on a cell list, O(N) per rebuild.
//
// Each sphere i gets a margin m_i at every rebuild, and a pair (i, j) is
// listed when |b| < r_i + r_j + m_i + m_j (minimum image across the periodic
// x and y boundaries). The list is rebuilt only when some sphere has moved
// more than its margin since the last build, so no contact can be missed in
// between. A resting sphere's margin is half the skin; with a lookahead time
// tau it is
//     m_i = min(skin / 2 + tau |v_i|, m_max),   m_max = d_min (less in a narrow box),
// |v_i| its speed at the rebuild: the few fast grains of a flowing bed get the
// margin they need for about tau, the bed under them a thin one, so that the
// list is rebuilt less often and holds fewer pairs than one skin for all
// would give (tau = 0: that single skin). tau is chosen at each rebuild, at
// most the given lookahead, by balancing the two costs per step: rebuilding
// (about N / T, the list rebuilt every T = tau / dt steps) against the pairs
// the margins add (about sum_i n_i tau |v_i| / d_min, n_i the partners of i
// within one skin, so a grain in a dense flow weighs more than one in flight).
// Their sum is least at
//     tau = sqrt(K N d_min dt / sum_i n_i |v_i|),   K = 25,
// N the mobile spheres, K the cost of a rebuild per sphere in listed pairs
// per step, fitted to the best fixed lookahead on three scenes (a flowing
// bidisperse bed: 150 steps, the model 152; a monodisperse one: 135; a dense
// dry flow on an incline, every grain moving: 40, the model 40). A fixed
// sphere never moves: its margin is 0. Which pairs touch never depends on the
// margins.
//
// Cells: edge h = 2 r_min + 2 m_99, m_99 the 99th percentile of the mobile
// spheres' margins (the skin when tau = 0), fitted to the box (L / floor(L / h),
// so any box length works); in z the cells span the particles' current
// extent, so grains leaving the bed in saltation are still found. A cell's
// members are ordered by key (radius, margin), ascending; a sphere searches
// for the partners of smaller key, whose range is at most
// 2 r_i + m_i + max(m_i, M_i) (M_i the largest margin of the smaller spheres),
// in the ceil(range / h) cells around it (exact for any size ratio; a cell
// whose box lies beyond that range is skipped), and for those of equal key
// only in the forward half of that stencil (the cells after its own, in
// (z, y, x) order) and among the larger ids of its own cell: each pair is
// found once, and the search of a cell stops at its first member of larger
// key (in the backward half, at its first equal one). A pair is listed as (larger sphere, smaller one), equal ones
// as (smaller id, larger id), whichever sphere found it. The threads search
// contiguous blocks of spheres in cell order; the pairs are then grouped by
// their first sphere, in the order found, so the list is the same on any
// thread count.
//
// History (the contact law's, e.g. the tangential spring, of touching pairs)
// is carried across rebuilds by the pair's particle indices, which change only
// when the particles are reordered, and the list follows that (followReorder)
// before the next rebuild: each new pair looks for its partner
// among the old list's pairs of its first sphere (the lists are grouped by
// first sphere, the wall contacts by sphere too); new pairs start at 0.
#pragma once

#include <cstdint>
#include <vector>

#include "bedload/core/export.hpp"
#include "bedload/data/particles.hpp"
#include "bedload/interfaces/contact_law.hpp"
#include "bedload/io/state_archive.hpp"

namespace bedload {

class BEDLOAD_API NeighbourList {
 public:
  // `skin`: the Verlet skin of a pair of resting spheres (m); `lookahead`: the
  // longest time tau a sphere's margin grows with its speed over (s; 0: one skin
  // for all); `history_size`: doubles of contact-law history per pair (ContactLaw::historySize()).
  NeighbourList(double skin, double lookahead, int history_size)
      : skin_(skin), lookahead_(lookahead), history_size_(history_size), pairs_(history_size), walls_(history_size),
        next_pairs_(history_size) {}

  // Throws std::invalid_argument when the box is too small for the minimum image.
  void checkScene(const Particles& particles) const;
  // Rebuilds if needed (or if `force`); wraps positions into the box when it does.
  // `time_step`: the step of the coming steps (s; the lookahead's cost balance;
  // 0 before any step: the longest lookahead). Returns true when the list was rebuilt.
  bool update(Particles& particles, double time_step, bool force = false);

  ContactPairs& pairs() { return pairs_; }
  const ContactPairs& pairs() const { return pairs_; }
  WallContacts& wallContacts() { return walls_; }
  const WallContacts& wallContacts() const { return walls_; }
  double skin() const { return skin_; }
  double lookahead() const { return lookahead_; }
  // The largest margin a sphere of this scene can get (m).
  double largestMargin(const Particles& particles) const;
  std::int64_t rebuildCount() const { return rebuilds_; }
  // m_i of each particle, from the last rebuild (m).
  const std::vector<double>& margins() const { return margin_; }
  // The particles cell by cell, the cells along a Z-order (Morton) curve of
  // their (x, y, z) indices, each cell's members in their search order, from
  // the last rebuild's cells: for Particles::reorder, so that grains close in
  // space sit close in memory.
  ParticleOrder spatialOrder() const;
  // After Particles::reorder(order): the lists' particle indices renamed (each
  // pair keeps its history and its first sphere), grouped by first sphere
  // again, and the per-particle arrays (reference positions, margins, cells) reordered.
  void followReorder(const ParticleOrder& order);
  // Bytes held by the pair and wall lists (with their history), the cells and the reference positions.
  std::size_t memoryBytes() const;
  // Checkpoint: the lists with their history, the positions of the last build
  // and the margins (which decide the next rebuild) and the skin and lookahead
  // (a list restored with others is rebuilt at the next update); the cells are
  // rebuilt with the list. Restoring checks every index against `particles`
  // (CheckpointError when one is out of range or the arrays differ in length).
  void save(const StateWriter& out) const;
  void restore(const StateReader& in, const Particles& particles);

 private:
  bool needsRebuild(const Particles& particles) const;
  void rebuild(Particles& particles, double time_step);
  double costBalancedLookahead(const Particles& particles, double time_step) const;
  void assignMargins(const Particles& particles, double time_step);
  double typicalMargin(const Particles& particles) const;
  void buildCells(const Particles& particles);
  void orderCellsByKey(const Particles& particles);
  void findPairs(const Particles& particles, ContactPairs& out, std::vector<std::int32_t>& start);
  struct FoundPair {  // a pair as the search lists it, before the grouping by first sphere
    std::int32_t first, second;
    std::int8_t shift_x, shift_y;
  };
  // The pairs one thread found, on cache lines of their own: every push_back
  // writes the vector's end, which two threads' vectors side by side would share.
  struct alignas(64) FoundBlock {
    std::vector<FoundPair> pairs;
    std::vector<std::int32_t> slots;  // listByFirst's: per sphere, its count, then the slot of its next pair
  };
  void findPartners(const Particles& particles, std::size_t member, std::vector<FoundPair>& found) const;
  void listByFirst(std::size_t particles, ContactPairs& out, std::vector<std::int32_t>& start);
  void slotsFromCounts(std::size_t particles, std::vector<std::int32_t>& start);
  void groupByFirst();
  void findWallContacts(const Particles& particles, WallContacts& out) const;
  void restoreHistory(const StateReader& list, Eigen::MatrixXd& history) const;
  void checkRestored(const Particles& particles) const;

  struct CellGrid {
    int nx = 1, ny = 1, nz = 1;
    double hx = 1.0, hy = 1.0, hz = 1.0, z0 = 0.0;
    std::vector<std::int32_t> start;    // first entry of each cell in `members`, size cells + 1
    std::vector<std::int32_t> members;  // particle indices sorted by cell, by ascending key (radius, margin) within one
    std::vector<std::int32_t> by_radius;  // particle indices by ascending radius
    // The members' positions, radii, margins, ids and fixed flags in member
    // order, so that the search reads a cell's members contiguously.
    std::vector<double> x, y, z, radius, margin;
    std::vector<std::int64_t> id;
    std::vector<std::uint8_t> fixed;
    std::vector<std::int32_t> cell_of;  // cell of each particle
  };

  double skin_, lookahead_;
  int history_size_;
  std::vector<double> margin_;                // m_i of each particle, from the last rebuild
  std::vector<double> smaller_margin_;        // per class: the largest margin of the classes of smaller diameter
  CellGrid grid_;
  ContactPairs pairs_;
  std::vector<std::int32_t> pairs_start_;  // pairs_ grouped by first sphere: its offsets (see groupStarts)
  WallContacts walls_;
  // Kept from rebuild to rebuild, so that a rebuild allocates (and first
  // touches) no new memory: the spare list the next one is built in, with its
  // offsets, and the search's scratch (the pairs each thread found, with the
  // slots they go to).
  ContactPairs next_pairs_;
  std::vector<std::int32_t> next_start_;
  std::vector<FoundBlock> found_;
  Eigen::Matrix3Xd reference_position_;
  std::int64_t rebuilds_ = 0;
};

}  // namespace bedload
