// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Subdivision masks: which points, with which weights, make the centroid of
// each rule.  The engine (subdivide.h) is the host; a mask is the policy, as
// in CGAL's Subdivision_method_3 (the PTQ host and Loop_mask_3).

#ifndef CGAL_MESHLESS_SUBDIVISION_MASKS_H
#define CGAL_MESHLESS_SUBDIVISION_MASKS_H

#include <CGAL/Meshless_subdivision/Weights.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Meshless_subdivision {

/// \ingroup PkgMeshlessSubdivisionMasks
/// Model of `SubdivisionMasks`: the paper's rules (Sec. 5.2), exactly as
/// written.  Refinement of the pair {p, q}: the weighted centroid of
/// N_p ∪ N_q (which holds p and q); averaging of p: the weighted centroid of
/// N_p, p excluded.  The weights come from a `SubdivisionWeights` policy.
/// \cgalModels `SubdivisionMasks`
/// \tparam Weights a model of `SubdivisionWeights`.
template <class Weights = Uniform_weights>
class Natural_neighbour_masks {
 public:
  /// tells the engine that this is a masks class, not a weights policy
  static constexpr bool is_subdivision_masks = true;
  /// the averaging mask of p is N_p (see `Centroid_use::averaging`)
  static constexpr bool one_ring_averaging = true;
  /// creates the paper's masks with the weights `weights`.
  explicit Natural_neighbour_masks(const Weights& weights = Weights()) : weights_(weights) {}

  /// fills `indices` with N_p ∪ N_q (sorted) and `weights` with their normalised weights.
  template <class Oracle>
  void refinement_mask(const Oracle& oracle, std::size_t p, std::size_t q, std::vector<std::size_t>& indices,
                       std::vector<double>& weights) const {
    const auto& np = oracle.natural_neighbors(p);
    const auto& nq = oracle.natural_neighbors(q);
    indices.clear();
    indices.reserve(np.size() + nq.size() + 2);
    std::set_union(np.begin(), np.end(), nq.begin(), nq.end(), std::back_inserter(indices));
    for (std::size_t s : {p, q}) {  // already there when the relation is symmetric
      auto it = std::lower_bound(indices.begin(), indices.end(), s);
      if (it == indices.end() || *it != s) indices.insert(it, s);
    }
    fill_weights(oracle, indices, p, q, weights);
  }

  /// fills `indices` with N_p and `weights` with their normalised weights.
  template <class Oracle>
  void averaging_mask(const Oracle& oracle, std::size_t p, std::vector<std::size_t>& indices,
                      std::vector<double>& weights) const {
    indices = oracle.natural_neighbors(p);
    fill_weights(oracle, indices, p, p, weights);
  }

 private:
  // The reference distance of x is d(p, x) for the averaging of p and
  // (d(p, x) + d(q, x)) / 2 for the refinement of {p, q}.
  template <class Oracle>
  void fill_weights(const Oracle& oracle, const std::vector<std::size_t>& nb, std::size_t p, std::size_t q,
                    std::vector<double>& w) const {
    w.resize(nb.size());
    double sum = 0.;
    for (std::size_t k = 0; k < nb.size(); ++k) {
      double d = 0.;
      if (Weights::needs_distances) {
        d = oracle.geodesic_distance(p, nb[k]);
        if (q != p) d = 0.5 * (d + oracle.geodesic_distance(q, nb[k]));
      }
      sum += (w[k] = weights_(d));
    }
    for (double& x : w) x /= sum;
  }

  Weights weights_;
};

/// \ingroup PkgMeshlessSubdivisionMasks
/// Model of `SubdivisionMasks` beyond the paper (its Sec. 7 asks for a more
/// systematic choice of weights), in the "refine, then average" form of the
/// paper's refs. [50, 51].  Refinement of {p, q}: the geodesic midpoint of p
/// and q.  Averaging of p: the weighted centroid of {p} ∪ N_p, with weight
/// 1 - alpha on p and alpha * d_j^e / sum_k d_k^e on neighbour j, where d_j is
/// the geodesic distance from p to j and e the `exponent`.
///
/// Why: with exact natural neighbours, distinct pairs give distinct midpoints
/// (no coinciding refinement points), and the new points sit halfway between
/// their parents as Loop's do.  The averaging pulls p more towards its
/// farther neighbours than its nearer ones, which evens the spacing (a
/// relaxation) while it still averages out noise normal to the manifold.
/// (On a regular valence-6 triangulation, Loop's masks are exactly this split
/// followed by the averaging with alpha = 3/4, e = 0 over the split mesh.)
/// The defaults alpha = 0.4, e = 2 were chosen on the sphere experiment;
/// see the design document for the figures beside Loop's.
/// \cgalModels `SubdivisionMasks`
class Midpoint_masks {
 public:
  /// tells the engine that this is a masks class, not a weights policy
  static constexpr bool is_subdivision_masks = true;
  /// the averaging mask of p is {p} ∪ N_p (see `Centroid_use::averaging`)
  static constexpr bool one_ring_averaging = true;
  /// creates the masks with the weight `alpha` moved from p to its
  /// neighbours and the exponent `exponent` of their distances.
  /// Throws `std::invalid_argument` unless 0 < alpha <= 1 and exponent >= 0.
  explicit Midpoint_masks(double alpha = 0.4, double exponent = 2.) : alpha_(alpha), exponent_(exponent) {
    if (!(alpha > 0. && alpha <= 1.)) throw std::invalid_argument("Midpoint_masks: alpha must be in (0, 1]");
    if (!(exponent >= 0.)) throw std::invalid_argument("Midpoint_masks: the exponent must be >= 0");
  }
  /// fills `indices` with {p, q} and `weights` with {1/2, 1/2}.
  template <class Oracle>
  void refinement_mask(const Oracle&, std::size_t p, std::size_t q, std::vector<std::size_t>& indices,
                       std::vector<double>& weights) const {
    indices.assign({p, q});
    weights.assign({0.5, 0.5});
  }
  /// fills `indices` with {p} ∪ N_p and `weights` as described above.
  template <class Oracle>
  void averaging_mask(const Oracle& oracle, std::size_t p, std::vector<std::size_t>& indices,
                      std::vector<double>& weights) const {
    const auto& np = oracle.natural_neighbors(p);
    indices.assign(1, p);
    weights.assign(1, 1. - alpha_);
    double sum = 0.;
    for (std::size_t j : np) {
      const double w = exponent_ == 0. ? 1. : std::pow(oracle.geodesic_distance(p, j), exponent_);
      indices.push_back(j);
      weights.push_back(w);
      sum += w;
    }
    for (std::size_t k = 1; k < weights.size(); ++k) weights[k] *= alpha_ / sum;
  }
  /// returns the weight moved from p to its neighbours.
  double alpha() const { return alpha_; }
  /// returns the exponent of the neighbour distances in the averaging weights.
  double exponent() const { return exponent_; }

 private:
  double alpha_, exponent_;
};

namespace internal {
template <class T, class = void>
struct is_masks : std::false_type {};
template <class T>
struct is_masks<T, typename std::enable_if<T::is_subdivision_masks>::type> : std::true_type {};

}  // namespace internal

}  // namespace Meshless_subdivision
}  // namespace CGAL

#endif  // CGAL_MESHLESS_SUBDIVISION_MASKS_H
