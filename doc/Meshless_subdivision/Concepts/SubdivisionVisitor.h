/*!
\ingroup PkgMeshlessSubdivisionConcepts
\cgalConcept

The concept `SubdivisionVisitor` is told by the engine (`subdivide()`,
`subdivide_point_set()`, named parameter `visitor`) when the oracle is reset on
the points of a level: before the reset and once the natural neighbours are
known.  It reads the oracle (its statistics, its warnings) and may keep state;
it changes nothing in the subdivision.  The engine copies the visitor: pass
`std::ref(visitor)` to visit an object of the caller's.

An exception that leaves the oracle's `reset()` leaves the engine between the
two calls: a visitor that saw `before_reset()` without `after_reset()` knows
which reset failed (the command-line tool maps a refusal of the input points
to a usage error that way).

`Progress::iteration` is the iteration under way (from 1) and `Progress::step`
the reset's place in it: 0 for the reset on the points of the level (the
first iteration's input), 2, 4, ... for the resets before each averaging step.

\cgalHasModel `CGAL::Meshless_subdivision::Default_subdivision_visitor` (does nothing)
*/
class SubdivisionVisitor {
public:
  /// called before the oracle is reset on the points of a level
  template <class Oracle>
  void before_reset(const Oracle& oracle, const CGAL::Meshless_subdivision::Progress& where);
  /// called after the reset, when the oracle's natural neighbours are known
  template <class Oracle>
  void after_reset(const Oracle& oracle, const CGAL::Meshless_subdivision::Progress& where);
};
