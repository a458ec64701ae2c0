// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// The one include a user needs: the engine, the oracles, the weights and the
// point traits.  The Loop comparison (OpenMesh), the metrics, the pictures
// (libpng) and the IO have headers of their own.

#ifndef CGAL_MESHLESS_SUBDIVISION_H
#define CGAL_MESHLESS_SUBDIVISION_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/Sphere_projector.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>

#endif  // CGAL_MESHLESS_SUBDIVISION_H
