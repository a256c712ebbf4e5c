// Texture coordinates (u, v) of a surface point, per shape type:
//   sphere  u = ½ + atan2(d_z, d_x)/(2π) around the y axis, v = acos(d_y)/π from the top pole,
//           d the unit direction from the centre in the sphere's object space (its transform's
//           rotation undone, so a rotated sphere carries its texture along);
//   plane   world-space distances along two axes in the plane: t_u = normalise(x − (x·N)N)
//           (the z axis instead when N is along x), t_v = t_u × N, u = (P − point)·t_u,
//           v = (P − point)·t_v;
//   quad    P = corner + u·edge1 + v·edge2, (u, v) ∈ [0, 1]²;
//   mesh    the vertices' "uvs" interpolated with the hit's barycentrics, or (0, 0) without.
#pragma once
#include <Imath/ImathVec.h>

#include "../scene/scene.h"
#include "ray.h"

namespace spectral {

Imath::V2f surfaceUV(const Shape& shape, const Hit& hit);

}  // namespace spectral
