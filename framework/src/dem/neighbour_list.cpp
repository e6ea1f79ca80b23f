#include "bedload/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "bedload/core/memory_bytes.hpp"
#include "bedload/core/thread_blocks.hpp"

namespace bedload {

namespace {

// K of the lookahead's cost balance (NeighbourList::costBalancedLookahead):
// a rebuild per sphere against a listed pair per step, fitted on three scenes.
constexpr double kRebuildToPairCost = 25.0;

// The offsets of entries grouped by key in ascending order (keys in [0, keys)):
// the entries of key k are [start[k], start[k + 1]). For a list grouped by
// first sphere, the pairs of each sphere; for the particles by cell, the
// members of each cell.
void groupStarts(const std::vector<std::int32_t>& key, std::size_t keys, std::vector<std::int32_t>& start) {
  start.assign(keys + 1, 0);
  for (const std::int32_t k : key) ++start[static_cast<std::size_t>(k) + 1];
  for (std::size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
}

// Copies into the new list the history of each of its entries that the old
// list held: the old list is grouped by first sphere (offsets `old_start`, see
// groupStarts), and a sphere has a partner (a sphere, or a wall) once in a list
// (one periodic image is in range). Particle indices are stable between
// rebuilds (a reorder renames the old list's too, see followReorder), so they
// key an entry as well as ids would. The other entries keep the zero history
// they were listed with.
void carryHistory(const std::vector<std::int32_t>& old_start, const std::vector<std::int32_t>& old_partner,
                  const Eigen::MatrixXd& old_history, const std::vector<std::int32_t>& first,
                  const std::vector<std::int32_t>& partner, Eigen::MatrixXd& history) {
  if (history.rows() == 0) return;
  const auto count = static_cast<std::ptrdiff_t>(first.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t c = 0; c < count; ++c) {
    const auto i = static_cast<std::size_t>(first[static_cast<std::size_t>(c)]);
    if (i + 1 >= old_start.size()) continue;  // appended since the old list
    for (auto e = old_start[i]; e < old_start[i + 1]; ++e) {
      if (old_partner[static_cast<std::size_t>(e)] != partner[static_cast<std::size_t>(c)]) continue;
      history.col(c) = old_history.col(e);
      break;
    }
  }
}

// A stable order of a restored list by first sphere; empty when it is grouped
// already (as every list this build writes is; a checkpoint of an earlier
// build may hold another order).
std::vector<std::size_t> orderByFirst(const std::vector<std::int32_t>& first) {
  if (std::is_sorted(first.begin(), first.end())) return {};
  std::vector<std::size_t> order(first.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return first[a] < first[b]; });
  return order;
}

// v's bits spread to every third bit (v < 2^21), for a Morton code.
std::uint64_t spreadToThirdBits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

int cellIndex(double coordinate, double origin, double edge, int count) {
  const int cell = static_cast<int>(std::floor((coordinate - origin) / edge));
  return std::clamp(cell, 0, count - 1);
}

// Cells to visit along one axis, unwrapped in a periodic one (see PeriodicCell).
struct AxisRange {
  int first, count;
};

AxisRange axisRange(int centre, int reach, int cells, bool periodic) {
  if (periodic) return {centre - reach, 2 * reach + 1};
  const int lo = std::max(0, centre - reach);
  const int hi = std::min(cells - 1, centre + reach);
  return {lo, hi - lo + 1};
}

// A stencil cell index wrapped into the box, and the periodic image it stands for:
// the particles of `cell` seen at their position + image * L, so no pair needs a
// minimum-image search. At most one image of a partner lies within the
// interaction range (the box exceeds twice the range, checkScene), so a stencil
// wider than the box visits a cell twice, at two images, and lists no pair twice.
struct PeriodicCell {
  int cell, image;
};

PeriodicCell periodicCell(int cell, int cells) {
  const int image = cell >= 0 ? cell / cells : -((cells - 1 - cell) / cells);
  return {cell - image * cells, image};
}

// The squared distance from a coordinate to the cell [low, low + edge] along
// one axis (0 inside; unwrapped cells in a periodic axis).
double squaredGap(double coordinate, double low, double edge) {
  const double gap = std::max({low - coordinate, coordinate - (low + edge), 0.0});
  return gap * gap;
}

// Which half of the stencil the cell at offset (dz, dy, dx) from a sphere's own
// cell lies in: +1 forward (lexicographically after (0, 0, 0)), -1 backward, 0
// the own cell. Offsets are unwrapped, so a cell seen at two periodic images
// lies at two offsets; each pair of equal spheres in different cells is seen
// forward from exactly one of them.
int stencilSide(int dz, int dy, int dx) {
  if (dz != 0) return dz > 0 ? 1 : -1;
  if (dy != 0) return dy > 0 ? 1 : -1;
  if (dx != 0) return dx > 0 ? 1 : -1;
  return 0;
}

// Particle indices by ascending radius (ties by index), kept while the radii stay sorted by it.
void sortByRadius(const std::vector<double>& radius, std::vector<std::int32_t>& order) {
  const auto sorted = [&] {
    for (std::size_t k = 1; k < order.size(); ++k)
      if (radius[static_cast<std::size_t>(order[k - 1])] > radius[static_cast<std::size_t>(order[k])]) return false;
    return true;
  };
  if (order.size() == radius.size() && sorted()) return;
  order.resize(radius.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return radius[static_cast<std::size_t>(a)] < radius[static_cast<std::size_t>(b)];
  });
}

}  // namespace

// The smallest diameter, or less in a box too narrow for it (the minimum image
// needs L > 2 (2 r_max + 2 m_max)); never less than half the skin.
double NeighbourList::largestMargin(const Particles& particles) const {
  if (lookahead_ <= 0.0) return 0.5 * skin_;
  const double max_radius = 0.5 * particles.largestDiameter();
  const double box_room = 0.9 * (0.25 * std::min(particles.box.length_x, particles.box.length_y) - max_radius);
  return std::max(0.5 * skin_, std::min(particles.smallestDiameter(), box_room));
}

void NeighbourList::checkScene(const Particles& particles) const {
  const double max_radius = 0.5 * particles.largestDiameter();
  const double cutoff = 2.0 * (max_radius + largestMargin(particles));
  for (const auto& [name, length] : {std::pair{"x", particles.box.length_x}, std::pair{"y", particles.box.length_y}}) {
    if (!(length > 2.0 * cutoff))
      throw std::invalid_argument("the periodic box length in " + std::string(name) + " (" + std::to_string(length) +
                                  " m) must exceed twice the largest interaction range 2 (2 r_max + 2 m_max) = " +
                                  std::to_string(2.0 * cutoff) + " m");
  }
}

bool NeighbourList::update(Particles& particles, double time_step, bool force) {
  if (!force && !needsRebuild(particles)) return false;
  rebuild(particles, time_step);
  return true;
}

bool NeighbourList::needsRebuild(const Particles& particles) const {
  if (reference_position_.cols() != particles.position.cols() || margin_.size() != particles.size()) return true;
  if (particles.size() == 0) return false;
  bool moved_far = false;
  const Eigen::Index n = particles.position.cols();
  const double* margin = margin_.data();
#pragma omp parallel for schedule(static) reduction(|| : moved_far)
  for (Eigen::Index i = 0; i < n; ++i)
    moved_far = moved_far || (particles.position.col(i) - reference_position_.col(i)).squaredNorm() > margin[i] * margin[i];
  return moved_far;
}

// The new list is built in the spare one (next_pairs_) and the two are swapped:
// the lists, and the search's scratch, keep their memory from rebuild to rebuild.
void NeighbourList::rebuild(Particles& particles, double time_step) {
  assignMargins(particles, time_step);  // before the wrap: it reads the old list's pairs at their images
  particles.wrapIntoBox();
  buildCells(particles);
  const std::size_t n = particles.size();
  if (pairs_start_.size() != n + 1) groupStarts(pairs_.first, n, pairs_start_);  // restored, or particles added
  findPairs(particles, next_pairs_, next_start_);
  carryHistory(pairs_start_, pairs_.second, pairs_.history, next_pairs_.first, next_pairs_.second, next_pairs_.history);
  std::swap(pairs_, next_pairs_);
  std::swap(pairs_start_, next_start_);

  WallContacts walls(history_size_);
  findWallContacts(particles, walls);
  if (walls_.size() > 0 && walls.size() > 0) {
    std::vector<std::int32_t> old_start;
    groupStarts(walls_.particle, n, old_start);
    carryHistory(old_start, walls_.wall, walls_.history, walls.particle, walls.wall, walls.history);
  }
  walls_ = std::move(walls);

  reference_position_ = particles.position;
  ++rebuilds_;
}

// tau = min(lookahead, sqrt(K N d_min dt / sum_i n_i |v_i|)) over the mobile
// spheres, n_i the partners of i within a gap of one skin on the list being
// replaced (every such pair is on it: each mobile margin is at least half the
// skin), summed pair by pair. The longest lookahead before any step (dt = 0)
// or with no sphere in motion.
double NeighbourList::costBalancedLookahead(const Particles& p, double time_step) const {
  if (lookahead_ <= 0.0 || time_step <= 0.0) return lookahead_;
  const auto mobileSpeed = [&](std::int32_t i) {
    const auto k = static_cast<std::size_t>(i);
    return p.fixed[k] != 0 ? 0.0 : p.velocity.col(static_cast<Eigen::Index>(k)).norm();
  };
  const double lx = p.box.length_x, ly = p.box.length_y;
  double crowded_speed = 0.0;
  for (std::size_t c = 0; c < pairs_.size(); ++c) {
    const auto i = pairs_.first[c], j = pairs_.second[c];
    const Eigen::Vector3d shift(pairs_.shift_x[c] * lx, pairs_.shift_y[c] * ly, 0.0);
    const double reach = p.radius[static_cast<std::size_t>(i)] + p.radius[static_cast<std::size_t>(j)] + skin_;
    if ((p.position.col(j) + shift - p.position.col(i)).squaredNorm() < reach * reach)
      crowded_speed += mobileSpeed(i) + mobileSpeed(j);
  }
  if (crowded_speed <= 0.0) return lookahead_;
  const double mobile = static_cast<double>(p.mobileCount());
  return std::min(lookahead_, std::sqrt(kRebuildToPairCost * mobile * p.smallestDiameter() * time_step / crowded_speed));
}

// m_i = min(skin / 2 + tau |v_i|, m_max) for a mobile sphere (tau from
// costBalancedLookahead, m_max from largestMargin), 0 for a fixed one; per
// class, the largest margin of the classes of smaller diameter.
void NeighbourList::assignMargins(const Particles& particles, double time_step) {
  const double rest = 0.5 * skin_, cap = largestMargin(particles);
  const double tau = costBalancedLookahead(particles, time_step);
  const std::size_t n = particles.size();
  margin_.resize(n);
  std::vector<double> class_margin(particles.classes.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = particles.velocity.col(static_cast<Eigen::Index>(i)).norm();
    margin_[i] = particles.fixed[i] != 0 ? 0.0 : std::min(cap, rest + tau * speed);
    double& largest = class_margin[static_cast<std::size_t>(particles.class_index[i])];
    largest = std::max(largest, margin_[i]);
  }
  smaller_margin_.assign(particles.classes.size(), 0.0);
  for (std::size_t a = 0; a < particles.classes.size(); ++a)
    for (std::size_t b = 0; b < particles.classes.size(); ++b)
      if (particles.classes[b].diameter < particles.classes[a].diameter)
        smaller_margin_[a] = std::max(smaller_margin_[a], class_margin[b]);
}

// The 99th percentile of the mobile spheres' margins (half the skin when there is none).
double NeighbourList::typicalMargin(const Particles& particles) const {
  std::vector<double> mobile;
  mobile.reserve(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (particles.fixed[i] == 0) mobile.push_back(margin_[i]);
  if (mobile.empty()) return 0.5 * skin_;
  const auto percentile = mobile.begin() + static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(mobile.size() - 1));
  std::nth_element(mobile.begin(), percentile, mobile.end());
  return *percentile;
}

void NeighbourList::buildCells(const Particles& particles) {
  double min_radius = std::numeric_limits<double>::infinity();
  for (const double r : particles.radius) min_radius = std::min(min_radius, r);
  const double edge = particles.size() == 0 ? 1.0 : 2.0 * (min_radius + typicalMargin(particles));
  CellGrid& g = grid_;
  g.nx = std::max(1, static_cast<int>(std::floor(particles.box.length_x / edge)));
  g.ny = std::max(1, static_cast<int>(std::floor(particles.box.length_y / edge)));
  g.hx = particles.box.length_x / g.nx;
  g.hy = particles.box.length_y / g.ny;
  g.hz = edge;
  const auto z = particles.position.row(2);
  g.z0 = particles.size() == 0 ? 0.0 : z.minCoeff();
  const double height = particles.size() == 0 ? 0.0 : z.maxCoeff() - g.z0;
  const double layers = std::floor(height / edge) + 1.0;
  if (!(layers < 1.0e6))
    throw std::runtime_error("neighbour search: the particles span " + std::to_string(height) +
                             " m vertically, over a million cells; a particle has left the domain");
  g.nz = static_cast<int>(layers);

  const std::size_t n = particles.size();
  const std::size_t cells = static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny) * static_cast<std::size_t>(g.nz);
  g.cell_of.resize(n);
  const auto count = static_cast<Eigen::Index>(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < count; ++i) {
    const int cx = cellIndex(particles.position(0, i), 0.0, g.hx, g.nx);
    const int cy = cellIndex(particles.position(1, i), 0.0, g.hy, g.ny);
    const int cz = cellIndex(particles.position(2, i), g.z0, g.hz, g.nz);
    g.cell_of[static_cast<std::size_t>(i)] = (cz * g.ny + cy) * g.nx + cx;
  }
  groupStarts(g.cell_of, cells, g.start);
  sortByRadius(particles.radius, g.by_radius);
  g.members.resize(n);
  std::vector<std::int32_t> fill(g.start.begin(), g.start.end() - 1);
  for (const std::int32_t i : g.by_radius)
    g.members[static_cast<std::size_t>(fill[static_cast<std::size_t>(g.cell_of[static_cast<std::size_t>(i)])]++)] = i;
  orderCellsByKey(particles);
  g.x.resize(n);
  g.y.resize(n);
  g.z.resize(n);
  g.radius.resize(n);
  g.margin.resize(n);
  g.id.resize(n);
  g.fixed.resize(n);
#pragma omp parallel for schedule(static)
  for (Eigen::Index member = 0; member < count; ++member) {
    const auto m = static_cast<std::size_t>(member);
    const auto i = static_cast<std::size_t>(g.members[m]);
    const auto ci = static_cast<Eigen::Index>(i);
    g.x[m] = particles.position(0, ci);
    g.y[m] = particles.position(1, ci);
    g.z[m] = particles.position(2, ci);
    g.radius[m] = particles.radius[i];
    g.margin[m] = margin_[i];
    g.id[m] = particles.id[i];
    g.fixed[m] = particles.fixed[i];
  }
}

// Each cell's members, filled by ascending radius (ties by index), sorted by
// (radius, margin): a stable insertion sort, the cells holding a few each.
void NeighbourList::orderCellsByKey(const Particles& particles) {
  CellGrid& g = grid_;
  const auto before = [&](std::int32_t a, std::int32_t b) {
    const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
    return particles.radius[ia] < particles.radius[ib] ||
           (particles.radius[ia] == particles.radius[ib] && margin_[ia] < margin_[ib]);
  };
  for (std::size_t c = 0; c + 1 < g.start.size(); ++c) {
    const auto first = g.members.begin() + g.start[c], last = g.members.begin() + g.start[c + 1];
    for (auto k = first + 1; k < last; ++k)
      for (auto m = k; m > first && before(*m, *(m - 1)); --m) std::iter_swap(m, m - 1);
  }
}

void NeighbourList::findPairs(const Particles& p, ContactPairs& out, std::vector<std::int32_t>& start) {
  const auto blocks = static_cast<std::size_t>(omp_get_max_threads());
  found_.resize(blocks);
#pragma omp parallel num_threads(static_cast<int>(blocks))
  {
    auto& block = found_[static_cast<std::size_t>(omp_get_thread_num())].pairs;
    block.clear();
    const ItemRange share = threadShare(p.size());
    for (std::size_t k = share.begin; k < share.end; ++k) findPartners(p, k, block);
  }
  listByFirst(p.size(), out, start);
}

// The pairs of the sphere at place k of the cells' member order with its
// partners of smaller key (radius, margin), its equal ones in the forward half
// of its stencil and those of larger id in its own cell.
void NeighbourList::findPartners(const Particles& p, std::size_t k, std::vector<FoundPair>& found) const {
  const CellGrid& g = grid_;
  const std::int32_t i = g.members[k];
  const double xi = g.x[k], yi = g.y[k], zi = g.z[k], ri = g.radius[k], mi = g.margin[k];
  const std::int64_t id_i = g.id[k];
  const bool i_fixed = g.fixed[k] != 0;
  const int cell = g.cell_of[static_cast<std::size_t>(i)];
  const int cx = cell % g.nx, cy = (cell / g.nx) % g.ny, cz = cell / (g.nx * g.ny);
  const double reach_length =
      2.0 * ri + mi + std::max(mi, smaller_margin_[static_cast<std::size_t>(p.class_index[static_cast<std::size_t>(i)])]);
  const AxisRange ax = axisRange(cx, static_cast<int>(std::ceil(reach_length / g.hx)), g.nx, true);
  const AxisRange ay = axisRange(cy, static_cast<int>(std::ceil(reach_length / g.hy)), g.ny, true);
  const AxisRange az = axisRange(cz, static_cast<int>(std::ceil(reach_length / g.hz)), g.nz, false);
  // Cells wholly beyond the reach are skipped, slab by slab, row by row (the
  // slack covers a member rounded into the cell next to its own).
  const double reach_squared = std::pow(reach_length * (1.0 + 1e-9), 2);
  for (int kz = az.first; kz < az.first + az.count; ++kz) {
    const double gap_z = squaredGap(zi, g.z0 + kz * g.hz, g.hz);
    if (gap_z >= reach_squared) continue;
    for (int ky = ay.first; ky < ay.first + ay.count; ++ky) {
      const double gap_zy = gap_z + squaredGap(yi, ky * g.hy, g.hy);
      if (gap_zy >= reach_squared) continue;
      const PeriodicCell wy = periodicCell(ky, g.ny);
      for (int kx = ax.first; kx < ax.first + ax.count; ++kx) {
        if (gap_zy + squaredGap(xi, kx * g.hx, g.hx) >= reach_squared) continue;
        const PeriodicCell wx = periodicCell(kx, g.nx);
        const int side = stencilSide(kz - cz, ky - cy, kx - cx);
        const double bx0 = wx.image * p.box.length_x - xi, by0 = wy.image * p.box.length_y - yi;
        const auto c = static_cast<std::size_t>((kz * g.ny + wy.cell) * g.nx + wx.cell);
        for (auto m = static_cast<std::size_t>(g.start[c]); m < static_cast<std::size_t>(g.start[c + 1]); ++m) {
          const double rj = g.radius[m], mj = g.margin[m];
          const bool equal = rj == ri && mj == mi;
          if (rj > ri || (rj == ri && mj > mi) || (equal && side < 0)) break;  // the cell's members ascend in key
          if ((equal && side == 0 && g.id[m] <= id_i) || (i_fixed && g.fixed[m] != 0)) continue;
          const double bx = g.x[m] + bx0, by = g.y[m] + by0, bz = g.z[m] - zi;
          const double range = ri + rj + mi + mj;
          if (bx * bx + by * by + bz * bz >= range * range) continue;
          const std::int32_t j = g.members[m];
          if (rj == ri && g.id[m] < id_i)  // equal spheres are listed from the smaller id
            found.push_back({j, i, static_cast<std::int8_t>(-wx.image), static_cast<std::int8_t>(-wy.image)});
          else
            found.push_back({i, j, static_cast<std::int8_t>(wx.image), static_cast<std::int8_t>(wy.image)});
        }
      }
    }
  }
}

// Lists the pairs found by the threads' blocks (in block order) in `out`,
// grouped by their first sphere in ascending order (offsets in `start`, see
// groupStarts) and in the order found within a group (a stable counting sort):
// the contact kernels then read each sphere's pairs together, the history is
// carried by sphere, and the list is the same for any thread count. On the
// threads: each block counts its pairs by first sphere, the serial pass over
// the spheres gives each block the first slot of its pairs of each sphere
// (after those of the blocks before it), and each block writes its own.
void NeighbourList::listByFirst(std::size_t particles, ContactPairs& out, std::vector<std::int32_t>& start) {
  const auto blocks = static_cast<std::ptrdiff_t>(found_.size());
#pragma omp parallel for schedule(static, 1) num_threads(static_cast<int>(blocks))
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    FoundBlock& block = found_[static_cast<std::size_t>(b)];
    block.slots.assign(particles, 0);
    for (const FoundPair& pair : block.pairs) ++block.slots[static_cast<std::size_t>(pair.first)];
  }
  slotsFromCounts(particles, start);
  out.resizeUnset(static_cast<std::size_t>(start.back()));
#pragma omp parallel for schedule(static, 1) num_threads(static_cast<int>(blocks))
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    FoundBlock& block = found_[static_cast<std::size_t>(b)];
    for (const FoundPair& pair : block.pairs)
      out.setNew(static_cast<std::size_t>(block.slots[static_cast<std::size_t>(pair.first)]++), pair.first, pair.second,
                 pair.shift_x, pair.shift_y);
  }
}

// Each block's pair counts per first sphere become the slots of its first
// pair of each sphere, after the pairs of that sphere of the blocks before it;
// `start` gets the offsets of the spheres' groups.
void NeighbourList::slotsFromCounts(std::size_t particles, std::vector<std::int32_t>& start) {
  start.resize(particles + 1);
  start[0] = 0;
  for (std::size_t k = 0; k < particles; ++k) {
    std::int32_t slot = start[k];
    for (FoundBlock& block : found_) {
      const std::int32_t count = block.slots[k];
      block.slots[k] = slot;
      slot += count;
    }
    start[k + 1] = slot;
  }
}

std::size_t NeighbourList::memoryBytes() const {
  const auto list_bytes = [](const ContactPairs& list) {
    return heldBytes(list.first, list.second, list.shift_x, list.shift_y, list.loaded, list.history, list.force);
  };
  std::size_t found_bytes = heldBytes(found_, pairs_start_, next_start_);
  for (const auto& block : found_) found_bytes += heldBytes(block.pairs, block.slots);
  return found_bytes + list_bytes(pairs_) + list_bytes(next_pairs_) + heldBytes(walls_.particle, walls_.wall) +
         heldBytes(margin_, smaller_margin_, grid_.margin) +
         heldBytes(walls_.history, walls_.force) + heldBytes(grid_.start, grid_.members, grid_.cell_of, grid_.by_radius) +
         heldBytes(grid_.x, grid_.y, grid_.z, grid_.radius, grid_.id, grid_.fixed) +
         heldBytes(reference_position_);
}

void NeighbourList::save(const StateWriter& out) const {
  // The matrices grow by doubling: only the first size() columns are contacts.
  const auto listed = []<class Matrix>(const Matrix& values, std::size_t count) -> Matrix {
    return values.leftCols(static_cast<Eigen::Index>(count));
  };
  const StateWriter pairs = out.group("pairs");
  pairs.put("first", pairs_.first);
  pairs.put("second", pairs_.second);
  pairs.put("shift_x", pairs_.shift_x);
  pairs.put("shift_y", pairs_.shift_y);
  pairs.put("history", listed(pairs_.history, pairs_.size()));
  pairs.put("force", listed(pairs_.force, pairs_.size()));
  const StateWriter walls = out.group("walls");
  walls.put("particle", walls_.particle);
  walls.put("wall", walls_.wall);
  walls.put("history", listed(walls_.history, walls_.size()));
  walls.put("force", listed(walls_.force, walls_.size()));
  out.put("reference_position", reference_position_);
  out.put("margin", margin_);
  out.put("skin", skin_);
  out.put("lookahead", lookahead_);
  out.put("rebuilds", rebuilds_);
}

void NeighbourList::restore(const StateReader& in, const Particles& particles) {
  const StateReader pairs = in.group("pairs");
  pairs.get("first", pairs_.first);
  pairs.get("second", pairs_.second);
  pairs.get("shift_x", pairs_.shift_x);
  pairs.get("shift_y", pairs_.shift_y);
  pairs_.loaded.assign(pairs_.first.size(), 1);  // not saved: each pair is checked once more
  restoreHistory(pairs, pairs_.history);
  pairs.get("force", pairs_.force);
  const StateReader walls = in.group("walls");
  walls.get("particle", walls_.particle);
  walls.get("wall", walls_.wall);
  restoreHistory(walls, walls_.history);
  walls.get("force", walls_.force);
  checkRestored(particles);
  groupByFirst();
  in.get("reference_position", reference_position_);
  // A list built with other margins (a branch that changes the skin or the
  // lookahead, or a checkpoint from before margins) is rebuilt at the next update.
  const bool same_margins = in.has("margin") && in.getDouble("skin") == skin_ && in.getDouble("lookahead") == lookahead_;
  if (same_margins)
    in.get("margin", margin_);
  else
    margin_.clear();
  rebuilds_ = in.getInt("rebuilds");
}

// The restored lists index spheres and walls of this scene and hold one history and force per contact.
void NeighbourList::checkRestored(const Particles& particles) const {
  const auto fail = [](const std::string& what) {
    throw CheckpointError("checkpoint neighbour list: " + what + " (damaged)");
  };
  const std::size_t n = particles.size(), pairs = pairs_.first.size(), walls = walls_.particle.size();
  if (pairs_.second.size() != pairs || pairs_.shift_x.size() != pairs || pairs_.shift_y.size() != pairs ||
      static_cast<std::size_t>(pairs_.history.cols()) != pairs || static_cast<std::size_t>(pairs_.force.cols()) != pairs)
    fail("the pair arrays differ in length");
  if (walls_.wall.size() != walls || static_cast<std::size_t>(walls_.history.cols()) != walls ||
      static_cast<std::size_t>(walls_.force.cols()) != walls)
    fail("the wall-contact arrays differ in length");
  const auto sphere = [n](std::int32_t i) { return i >= 0 && static_cast<std::size_t>(i) < n; };
  for (std::size_t k = 0; k < pairs; ++k)
    if (!sphere(pairs_.first[k]) || !sphere(pairs_.second[k]))
      fail("pair " + std::to_string(k) + " names spheres " + std::to_string(pairs_.first[k]) + " and " +
           std::to_string(pairs_.second[k]) + " of " + std::to_string(n));
  for (std::size_t k = 0; k < walls; ++k)
    if (!sphere(walls_.particle[k]) || walls_.wall[k] < 0 || static_cast<std::size_t>(walls_.wall[k]) >= particles.walls.size())
      fail("wall contact " + std::to_string(k) + " names sphere " + std::to_string(walls_.particle[k]) + " and wall " +
           std::to_string(walls_.wall[k]));
}

ParticleOrder NeighbourList::spatialOrder() const {
  const CellGrid& g = grid_;
  const std::size_t cells = g.start.empty() ? 0 : g.start.size() - 1;
  std::vector<std::pair<std::uint64_t, std::int32_t>> by_code(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const auto cell = static_cast<std::uint64_t>(c), nx = static_cast<std::uint64_t>(g.nx),
               ny = static_cast<std::uint64_t>(g.ny);
    const std::uint64_t code = spreadToThirdBits(cell % nx) | spreadToThirdBits((cell / nx) % ny) << 1 |
                               spreadToThirdBits(cell / (nx * ny)) << 2;
    by_code[c] = {code, static_cast<std::int32_t>(c)};
  }
  std::sort(by_code.begin(), by_code.end());
  ParticleOrder order;
  order.reserve(g.members.size());
  for (const auto& [code, cell] : by_code)
    for (auto m = g.start[static_cast<std::size_t>(cell)]; m < g.start[static_cast<std::size_t>(cell) + 1]; ++m)
      order.push_back(g.members[static_cast<std::size_t>(m)]);
  return order;
}

void NeighbourList::followReorder(const ParticleOrder& order) {
  std::vector<std::int32_t> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_index[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
  const auto rename = [&](std::vector<std::int32_t>& indices) {
    for (std::int32_t& i : indices) i = new_index[static_cast<std::size_t>(i)];
  };
  rename(pairs_.first), rename(pairs_.second), rename(walls_.particle), rename(grid_.members);
  groupByFirst();
  followOrder(reference_position_, order), followOrder(margin_, order), followOrder(grid_.cell_of, order);
  grid_.by_radius.clear();  // sorted again at the next rebuild, ties by the new indices
}

// Lists restored in another order than by first sphere (see orderByFirst) are
// put in that order, which the carry of the history at the next rebuild needs.
void NeighbourList::groupByFirst() {
  if (const auto order = orderByFirst(pairs_.first); !order.empty()) {
    permuteByOrder(pairs_.first, order), permuteByOrder(pairs_.second, order);
    permuteByOrder(pairs_.shift_x, order), permuteByOrder(pairs_.shift_y, order), permuteByOrder(pairs_.loaded, order);
    permuteColumnsByOrder(pairs_.history, order), permuteColumnsByOrder(pairs_.force, order);
  }
  if (const auto order = orderByFirst(walls_.particle); !order.empty()) {
    permuteByOrder(walls_.particle, order), permuteByOrder(walls_.wall, order);
    permuteColumnsByOrder(walls_.history, order), permuteColumnsByOrder(walls_.force, order);
  }
  pairs_start_.clear();  // recomputed at the next rebuild
}

// Checkpoints before laws chose their history size kept the tangential spring as "tangential".
void NeighbourList::restoreHistory(const StateReader& list, Eigen::MatrixXd& history) const {
  history.resize(history_size_, 0);
  list.get(list.has("history") ? "history" : "tangential", history);
}

void NeighbourList::findWallContacts(const Particles& p, WallContacts& out) const {
  if (p.walls.empty()) return;
  for (std::size_t i = 0; i < p.size(); ++i) {  // grouped by sphere, for the carry of the history
    if (p.fixed[i] != 0) continue;
    for (std::size_t w = 0; w < p.walls.size(); ++w) {
      const Wall& wall = p.walls[w];
      const double distance = (p.position.col(static_cast<Eigen::Index>(i)) - wall.point).dot(wall.normal);
      if (distance < p.radius[i] + margin_[i]) out.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(w));
    }
  }
}

}  // namespace bedload
