#include "bedload/dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "bedload/core/memory_bytes.hpp"

namespace bedload {

namespace {

using Key = std::uint64_t;

Key pairKey(std::int64_t a, std::int64_t b) {
  return (static_cast<Key>(a) << 32) | static_cast<Key>(static_cast<std::uint32_t>(b));
}

// Touching entries (non-zero history) of the old list, sorted by key.
template <class KeyOf>
std::vector<std::pair<Key, Eigen::Index>> touchingEntries(const Eigen::MatrixXd& history, std::size_t count,
                                                           KeyOf key_of) {
  std::vector<std::pair<Key, Eigen::Index>> entries;
  for (std::size_t c = 0; c < count; ++c) {
    const auto col = static_cast<Eigen::Index>(c);
    if (history.col(col).squaredNorm() > 0.0) entries.emplace_back(key_of(c), col);
  }
  std::sort(entries.begin(), entries.end());
  return entries;
}

// Copies the history of pairs present in both lists into the new one.
template <class KeyOf>
void carryHistory(const std::vector<std::pair<Key, Eigen::Index>>& old_entries, const Eigen::MatrixXd& old_history,
                  Eigen::MatrixXd& new_history, std::size_t new_count, KeyOf new_key_of) {
  if (old_entries.empty()) return;
  for (std::size_t c = 0; c < new_count; ++c) {
    const Key key = new_key_of(c);
    auto found = std::lower_bound(old_entries.begin(), old_entries.end(), std::make_pair(key, Eigen::Index{0}));
    if (found != old_entries.end() && found->first == key)
      new_history.col(static_cast<Eigen::Index>(c)) = old_history.col(found->second);
  }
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

}  // namespace

void NeighbourList::checkScene(const Particles& particles) const {
  double max_radius = 0.0;
  for (const auto& particle_class : particles.classes) max_radius = std::max(max_radius, 0.5 * particle_class.diameter);
  const double cutoff = 2.0 * max_radius + skin_;
  for (const auto& [name, length] : {std::pair{"x", particles.box.length_x}, std::pair{"y", particles.box.length_y}}) {
    if (!(length > 2.0 * cutoff))
      throw std::invalid_argument("the periodic box length in " + std::string(name) + " (" + std::to_string(length) +
                                  " m) must exceed twice the largest interaction range 2 (2 r_max + skin) = " +
                                  std::to_string(2.0 * cutoff) + " m");
  }
}

bool NeighbourList::update(Particles& particles, bool force) {
  if (!force && !needsRebuild(particles)) return false;
  rebuild(particles);
  return true;
}

bool NeighbourList::needsRebuild(const Particles& particles) const {
  if (reference_position_.cols() != particles.position.cols()) return true;
  if (particles.size() == 0) return false;
  const double limit = 0.25 * skin_ * skin_;
  bool moved_far = false;
  const Eigen::Index n = particles.position.cols();
#pragma omp parallel for schedule(static) reduction(|| : moved_far)
  for (Eigen::Index i = 0; i < n; ++i)
    moved_far = moved_far || (particles.position.col(i) - reference_position_.col(i)).squaredNorm() > limit;
  return moved_far;
}

void NeighbourList::rebuild(Particles& particles) {
  particles.wrapIntoBox();
  buildCells(particles);
  const auto& id = particles.id;
  const auto pair_key = [&id](const ContactPairs& list) {
    return [&id, &list](std::size_t c) { return pairKey(id[static_cast<std::size_t>(list.first[c])], id[static_cast<std::size_t>(list.second[c])]); };
  };
  const auto wall_key = [&id](const WallContacts& list) {
    return [&id, &list](std::size_t c) { return pairKey(id[static_cast<std::size_t>(list.particle[c])], list.wall[c]); };
  };
  const auto old_pairs = touchingEntries(pairs_.history, pairs_.size(), pair_key(pairs_));
  const auto old_walls = touchingEntries(walls_.history, walls_.size(), wall_key(walls_));

  ContactPairs pairs(history_size_);
  findPairs(particles, pairs);
  carryHistory(old_pairs, pairs_.history, pairs.history, pairs.size(), pair_key(pairs));
  pairs_ = std::move(pairs);

  WallContacts walls(history_size_);
  findWallContacts(particles, walls);
  carryHistory(old_walls, walls_.history, walls.history, walls.size(), wall_key(walls));
  walls_ = std::move(walls);

  reference_position_ = particles.position;
  ++rebuilds_;
}

void NeighbourList::buildCells(const Particles& particles) {
  double min_radius = std::numeric_limits<double>::infinity();
  for (const double r : particles.radius) min_radius = std::min(min_radius, r);
  const double edge = particles.size() == 0 ? 1.0 : 2.0 * min_radius + skin_;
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
  g.start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    const int cx = cellIndex(particles.position(0, c), 0.0, g.hx, g.nx);
    const int cy = cellIndex(particles.position(1, c), 0.0, g.hy, g.ny);
    const int cz = cellIndex(particles.position(2, c), g.z0, g.hz, g.nz);
    g.cell_of[i] = (cz * g.ny + cy) * g.nx + cx;
    ++g.start[static_cast<std::size_t>(g.cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  g.members.resize(n);
  std::vector<std::int32_t> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    g.members[static_cast<std::size_t>(fill[static_cast<std::size_t>(g.cell_of[i])]++)] = static_cast<std::int32_t>(i);
}

void NeighbourList::findPairs(const Particles& p, ContactPairs& out) const {
  const CellGrid& g = grid_;
  const double lx = p.box.length_x, ly = p.box.length_y;
  const auto& x = p.position;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto ci = static_cast<Eigen::Index>(i);
    const double ri = p.radius[i];
    const bool i_fixed = p.fixed[i] != 0;
    const int cell = g.cell_of[i];
    const int cx = cell % g.nx, cy = (cell / g.nx) % g.ny, cz = cell / (g.nx * g.ny);
    const double reach_length = 2.0 * ri + skin_;
    const AxisRange ax = axisRange(cx, static_cast<int>(std::ceil(reach_length / g.hx)), g.nx, true);
    const AxisRange ay = axisRange(cy, static_cast<int>(std::ceil(reach_length / g.hy)), g.ny, true);
    const AxisRange az = axisRange(cz, static_cast<int>(std::ceil(reach_length / g.hz)), g.nz, false);
    for (int kz = az.first; kz < az.first + az.count; ++kz) {
      for (int ky = ay.first; ky < ay.first + ay.count; ++ky) {
        const PeriodicCell wy = periodicCell(ky, g.ny);
        for (int kx = ax.first; kx < ax.first + ax.count; ++kx) {
          const PeriodicCell wx = periodicCell(kx, g.nx);
          const double shift_x = wx.image * lx, shift_y = wy.image * ly;
          const auto c = static_cast<std::size_t>((kz * g.ny + wy.cell) * g.nx + wx.cell);
          for (auto m = g.start[c]; m < g.start[c + 1]; ++m) {
            const auto j = static_cast<std::size_t>(g.members[static_cast<std::size_t>(m)]);
            const double rj = p.radius[j];
            if (j == i || rj > ri || (rj == ri && p.id[j] < p.id[i])) continue;
            if (i_fixed && p.fixed[j] != 0) continue;
            const auto cj = static_cast<Eigen::Index>(j);
            const double bx = x(0, cj) + shift_x - x(0, ci), by = x(1, cj) + shift_y - x(1, ci);
            const double bz = x(2, cj) - x(2, ci);
            const double range = ri + rj + skin_;
            if (bx * bx + by * by + bz * bz < range * range)
              out.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                       static_cast<std::int8_t>(wx.image), static_cast<std::int8_t>(wy.image));
          }
        }
      }
    }
  }
}

std::size_t NeighbourList::memoryBytes() const {
  return heldBytes(pairs_.first, pairs_.second, pairs_.shift_x, pairs_.shift_y, pairs_.loaded) +
         heldBytes(pairs_.history, pairs_.force) + heldBytes(walls_.particle, walls_.wall) +
         heldBytes(walls_.history, walls_.force) + heldBytes(grid_.start, grid_.members, grid_.cell_of) +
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
  out.put("skin", skin_);
  out.put("rebuilds", rebuilds_);
}

void NeighbourList::restore(const StateReader& in) {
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
  in.get("reference_position", reference_position_);
  // A list built with another skin (a branch that changes it) is rebuilt at the next update.
  if (!in.has("skin") || in.getDouble("skin") != skin_) reference_position_.resize(3, 0);
  rebuilds_ = in.getInt("rebuilds");
}

// Checkpoints before laws chose their history size kept the tangential spring as "tangential".
void NeighbourList::restoreHistory(const StateReader& list, Eigen::MatrixXd& history) const {
  history.resize(history_size_, 0);
  list.get(list.has("history") ? "history" : "tangential", history);
}

void NeighbourList::findWallContacts(const Particles& p, WallContacts& out) const {
  for (std::size_t w = 0; w < p.walls.size(); ++w) {
    const Wall& wall = p.walls[w];
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.fixed[i] != 0) continue;
      const double distance = (p.position.col(static_cast<Eigen::Index>(i)) - wall.point).dot(wall.normal);
      if (distance < p.radius[i] + skin_) out.push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(w));
    }
  }
}

}  // namespace bedload
