// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The discrete geodesic Voronoi diagram of a large band by regions: the
// band's blocks cut into cubes of a side chosen from the points alone, each
// cube's labels marched from the sources near it over the cube and a halo
// around it, the cubes on TBB's threads.  The same contacts for any number
// of threads.

#ifndef CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_REGIONS_H
#define CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_REGIONS_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/internal/Fast_marching.h>
#include <CGAL/Meshless_subdivision/internal/Sparse_band_grid.h>
#include <CGAL/Meshless_subdivision/internal/parallel.h>

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {
namespace internal {

/// The cut of a band into regions for `voronoi_contacts_by_regions()`.
template <int m>
struct Voronoi_regions {
  typedef std::array<std::int64_t, m> Cube;
  /// the side of a region's cube, in blocks (0: one region, the whole band)
  std::int64_t side = 0;
  /// the halo around a cube, in blocks
  std::int64_t halo = 0;
  /// per region: the blocks of its cube (its labels count), of its fringe
  /// (the blocks just outside cube and halo: closed to its march) and the
  /// points whose sources it marches
  std::vector<std::vector<std::uint32_t>> core, fringe;
  std::vector<std::vector<std::size_t>> sources;

  std::size_t size() const { return core.size(); }
};

/// the points per region that `make_voronoi_regions()` aims at: fewer
/// points are marched as one region (the halos would cost more than the
/// threads gain)
constexpr std::size_t voronoi_region_points = 8192;

/// cuts the band of `grid` around `points` (balls of radius at most
/// `radius`) into cubes of blocks that hold at most 2 `voronoi_region_points`
/// points each (as large as that allows), with a halo of `radius` + 2
/// `source_radius` and a block (a vertex's label comes from a source within
/// about `radius`, and the vertices its value depends on lie between them:
/// on 131072 points of a torus the contacts are those of one march over the
/// whole band with `radius` / 2 in place of `radius` already); one
/// region when there are fewer than twice that many points.  Depends on the
/// points, the grid and the radii only, not on the threads.
template <int m>
Voronoi_regions<m> make_voronoi_regions(const Sparse_band_grid<m>& grid, const Point_vector<m>& points,
                                        double radius, double source_radius) {
  typedef typename Voronoi_regions<m>::Cube Cube;
  Voronoi_regions<m> r;
  const std::size_t n = points.size();
  if (n < 2 * voronoi_region_points || grid.number_of_blocks() == 0) return r;
  const double block = grid.spacing() * double(Sparse_band_grid<m>::block_side);
  r.halo = std::int64_t(std::ceil((radius + 2. * source_radius) / block)) + 1;
  auto block_of = [&](const Vector<m>& p) {
    Cube b;
    for (int a = 0; a < m; ++a) b[a] = std::int64_t(std::floor((p[a] - grid.origin()[a]) / block));
    return b;
  };
  auto cube_of = [](const Cube& b, std::int64_t side) {
    Cube c;
    for (int a = 0; a < m; ++a) c[a] = b[a] >= 0 ? b[a] / side : -((-b[a] + side - 1) / side);
    return c;
  };
  // the side: from 4 halos on, 1.25 times larger each step, the last one
  // whose fullest cube holds at most 2 voronoi_region_points points (or 4
  // halos, when that one holds more already)
  std::vector<Cube> point_blocks(n);
  for (std::size_t i = 0; i < n; ++i) point_blocks[i] = block_of(points[i]);
  // (the number of non-empty cubes of a side, and the points of the fullest)
  auto cubes = [&](std::int64_t side) {
    std::map<Cube, std::size_t> count;
    std::size_t most = 0;
    for (const Cube& b : point_blocks) most = std::max(most, ++count[cube_of(b, side)]);
    return std::make_pair(count.size(), most);
  };
  std::int64_t side = 4 * r.halo;
  std::size_t number = cubes(side).first;
  for (;;) {
    const std::int64_t next = std::max(side + 1, side * 5 / 4);
    const auto c = cubes(next);
    if (c.second > 2 * voronoi_region_points || c.first <= 1) break;
    side = next;
    number = c.first;
  }
  if (number <= 1) return Voronoi_regions<m>();
  r.side = side;
  // the regions: the cubes that hold a band block, in increasing order
  std::map<Cube, std::size_t> index;
  const std::size_t blocks = grid.number_of_blocks();
  std::vector<Cube> block_coords(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const auto c = grid.coordinates(std::uint32_t(b * Sparse_band_grid<m>::block_size));
    for (int a = 0; a < m; ++a) block_coords[b][a] = c[a] / Sparse_band_grid<m>::block_side;
    index.emplace(cube_of(block_coords[b], side), 0);
  }
  std::size_t k = 0;
  for (auto& e : index) e.second = k++;
  r.core.resize(k);
  r.fringe.resize(k);
  r.sources.resize(k);
  // every cube within reach of a block (its cube and halo, or its fringe)
  const std::int64_t h = r.halo;
  auto for_each_cube_near = [&](const Cube& b, std::int64_t reach, auto&& f) {
    Cube lo = cube_of(b, side), hi = lo;
    for (int a = 0; a < m; ++a) {
      Cube t = b;
      t[a] = b[a] - reach;
      lo[a] = cube_of(t, side)[a];
      t[a] = b[a] + reach;
      hi[a] = cube_of(t, side)[a];
    }
    Cube c = lo;
    for (;;) {
      const auto it = index.find(c);
      if (it != index.end()) f(it->second, c);
      int a = 0;
      for (; a < m; ++a) {
        if (++c[a] <= hi[a]) break;
        c[a] = lo[a];
      }
      if (a == m) break;
    }
  };
  // the distance, in blocks, from block b to cube c (0 inside; the largest
  // over the axes)
  auto distance_to_cube = [side](const Cube& b, const Cube& c) {
    std::int64_t d = 0;
    for (int a = 0; a < m; ++a) {
      const std::int64_t lo = c[a] * side, hi = lo + side - 1;
      d = std::max(d, std::max(lo - b[a], b[a] - hi));
    }
    return d;
  };
  for (std::size_t b = 0; b < blocks; ++b)
    for_each_cube_near(block_coords[b], h + 1, [&](std::size_t reg, const Cube& c) {
      const std::int64_t d = distance_to_cube(block_coords[b], c);
      if (d <= 0)
        r.core[reg].push_back(std::uint32_t(b));
      else if (d == h + 1)
        r.fringe[reg].push_back(std::uint32_t(b));
    });
  // the sources: the points in the cube and its halo (the ball of band
  // vertices of one, of radius below a block, stays within the fringe: the
  // ball of a point beyond would start a front outside it)
  for (std::size_t i = 0; i < n; ++i)
    for_each_cube_near(point_blocks[i], h, [&](std::size_t reg, const Cube& c) {
      if (distance_to_cube(point_blocks[i], c) <= h) r.sources[reg].push_back(i);
    });
  return r;
}

/// the contacts of the discrete geodesic Voronoi diagram of `points` on
/// `grid` (see `label_contacts()`), marched region by region (see
/// `make_voronoi_regions()`): each region's labels by a march from its
/// sources over its cube and halo, closed at its fringe, its contacts
/// counted across the band edges from its cube's vertices in the + direction
/// of each axis.  The regions run on TBB's threads for `CGAL::Parallel_tag`,
/// each with its thread's workspace; their contacts are merged in the
/// regions' order.  Progress is reported between groups of regions.
template <int m, class ConcurrencyTag>
Label_contacts voronoi_contacts_by_regions(const Sparse_band_grid<m>& grid, const Point_vector<m>& points,
                                           double source_radius, const Voronoi_regions<m>& regions,
                                           const Stage_progress& progress = Stage_progress()) {
  typedef Fast_marching<m> Marching;
  constexpr std::uint32_t block_size = Sparse_band_grid<m>::block_size;
  const std::size_t k = regions.size();
  std::vector<Label_contacts> partial(k);
  auto one = [&](Marching& fm, std::size_t reg) {
    const std::vector<std::size_t>& ids = regions.sources[reg];
    Point_vector<m> sources;
    sources.reserve(ids.size());
    for (std::size_t i : ids) sources.push_back(points[i]);
    fm.close_blocks(regions.fringe[reg], true);
    fm.run(sources, source_radius);
    std::vector<std::uint64_t> keys;
    const auto global = [&ids](std::uint32_t l) { return std::uint32_t(ids[l]); };
    for (std::uint32_t b : regions.core[reg])
      append_contact_keys(fm, std::size_t(b) * block_size, std::size_t(b + 1) * block_size, global, keys);
    fm.reset();
    fm.close_blocks(regions.fringe[reg], false);
    count_contact_keys(keys, partial[reg]);
  };
  // (progress after each region that the calling thread marches; a
  // cancel there throws, and TBB passes the exception on to the caller)
  progress(0.);
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_same<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::enumerable_thread_specific<std::unique_ptr<Marching>> workspaces;
    std::atomic<std::size_t> done(0);
    const std::thread::id caller = std::this_thread::get_id();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 1), [&](const tbb::blocked_range<std::size_t>& range) {
      std::unique_ptr<Marching>& fm = workspaces.local();
      if (!fm) fm = std::make_unique<Marching>(grid, true);
      for (std::size_t reg = range.begin(); reg != range.end(); ++reg) {
        one(*fm, reg);
        const std::size_t d = ++done;
        if (std::this_thread::get_id() == caller) progress(double(d) / double(k));
      }
    });
  } else
#endif
  {
    Marching fm(grid, true);
    for (std::size_t reg = 0; reg < k; ++reg) {
      one(fm, reg);
      progress(double(reg + 1) / double(k));
    }
  }
  progress(1.);
  return merge_contacts(partial);
}

}  // namespace internal
}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_INTERNAL_VORONOI_REGIONS_H
