// Copyright (c) 2026 The Meshless subdivision authors.
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// The one include a user needs: the engine, the oracles (exact sphere,
// fast marching, extrinsic), the weights and masks, the Alexa-Adamson
// projector, the farthest point simplification and the point traits.  The Loop comparison (OpenMesh), the metrics, the pictures
// (libpng) and the IO have headers of their own.

#ifndef CGAL_MESHLESS_SUBDIVISION_H
#define CGAL_MESHLESS_SUBDIVISION_H

#include <CGAL/Meshless_subdivision/Point_traits.h>
#include <CGAL/Meshless_subdivision/Weights.h>
#include <CGAL/Meshless_subdivision/Sphere_projector.h>
#include <CGAL/Meshless_subdivision/Masks.h>
#include <CGAL/Meshless_subdivision/Exact_sphere_oracle.h>
#include <CGAL/Meshless_subdivision/Alexa_adamson_projector.h>
#include <CGAL/Meshless_subdivision/Fast_marching_oracle.h>
#include <CGAL/Meshless_subdivision/Extrinsic_oracle.h>
#include <CGAL/Meshless_subdivision/farthest_point_simplification.h>
#include <CGAL/Meshless_subdivision/sampling.h>
#include <CGAL/Meshless_subdivision/subdivide.h>
#include <CGAL/Meshless_subdivision/subdivide_point_set_3.h>

#endif  // CGAL_MESHLESS_SUBDIVISION_H
