// core/geometry.h — builders for the parts the manual's models are made of.
//
// Conventions for every builder: y is up; winding is counter-clockwise seen from outside (GL's
// default front face); normals are unit length and point outwards. `smooth` = one normal per
// vertex averaged over the surface's curvature (Gouraud-friendly); faceted = one normal per face
// (vertices duplicated). `mode` picks the GL primitive used where several make sense; builders
// accept only the modes listed beside them and return a Triangles mesh otherwise.
// The meshes returned have no id yet: pass them through core::finish().
// Triangles meshes are indexed; every other mode is a plain vertex array in draw order. Segment
// counts below the minimum (3 around, 2 stacks) are raised to it; non-positive or NaN sizes give an
// empty mesh. Around y, vertex i of n sits at angle 2*pi*i/n counter-clockwise seen from +y,
// starting on +x, so parts built with the same count share rim positions exactly.
#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh.h"

namespace lockstep::core::geometry {

// Axis-aligned box centred on the origin. Modes: Triangles, Quads. Always faceted.
Mesh box(glm::vec3 size, Prim mode = Prim::Triangles);
// Cylinder around +y from y=0 to y=height, `segments` around. Caps optional.
// Side modes: Triangles, TriangleStrip, QuadStrip, Quads. Caps exist only in Triangles mode (folded
// into the same mesh); the other modes give the side alone, so draw the caps with disk() (top cap:
// disk() translated to y=height, bottom: disk(..., down=true)). Strips hold the pairs
// (top_i, bottom_i), i = 0..segments; faceted strips give each face its own two pairs, joined by
// zero-area triangles/quads, since a shared strip vertex cannot carry two normals.
Mesh cylinder(float radius, float height, int segments, bool caps = true, bool smooth = true, Prim mode = Prim::Triangles);
// Truncated cone / frustum around +y: radius r0 at y=0, r1 at y=height (r1 = 0: a cone; r0 = 0: an
// upside-down one). Triangles. Smooth normals follow the slope; the tip gets one vertex per face
// whose normal is the slope normal at the face's middle angle. Caps only where the radius is > 0.
Mesh cone(float r0, float r1, float height, int segments, bool caps = true, bool smooth = true);
// Sphere centred on the origin, `slices` around y, `stacks` from pole to pole. Triangles (one vertex
// per face at each pole, so no degenerate triangles).
Mesh sphere(float radius, int slices, int stacks, bool smooth = true);
// Torus around the y axis: ring radius R, tube radius r (needs 0 < r < R). Triangles.
Mesh torus(float R, float r, int ringSegments, int tubeSegments, bool smooth = true);
// Disk (inner = 0) or annulus in the xz plane facing +y (or -y when `down`). Modes: Triangles, TriangleFan (disk only), Polygon (disk only).
// The fan is centre then the rim closed by repeating its first point; the polygon is the rim alone.
Mesh disk(float inner, float outer, int segments, bool down = false, Prim mode = Prim::Triangles);
// Right-angled wedge (prism with a triangular cross-section in xy: (0,0),(w,0),(0,h)), from z=-d/2 to z=d/2.
// Triangles, faceted (it is extrude() of that triangle).
Mesh wedge(float w, float h, float d);
// A simple (non-self-intersecting) 2D outline in xy, counter-clockwise, extruded from z=-depth/2 to
// z=+depth/2, with capped ends (ear-clipped, so concave outlines work). Side walls faceted.
// Triangles. A clockwise outline is reversed; repeated points (and a closing copy of the first) are
// dropped. Collinear points are kept, so caps and walls share every edge (watertight).
Mesh extrude(const std::vector<glm::vec2>& outline, float depth);
// Surface of revolution: a profile of (radius, y) points, bottom to top, revolved around y.
// Normals from the profile's slope (smooth) or per face. Triangles. Smooth normals at a profile
// point average its two segments' normals; repeat a point to make a crease there instead. Where the
// radius is 0 (a pole) each face gets its own vertex and the normal is straight down (profile start)
// or up (profile end), as for any smooth surface meeting the axis; for a pointed tip use cone().
// A closed solid needs the profile to start and end at radius 0. Negative radii: empty mesh.
Mesh revolve(const std::vector<glm::vec2>& profile, int segments, bool smooth = true);

// Appends b's vertices and indices to a (both must be Triangles, indexed or not); for folding parts.
// Other polygon modes are first expanded to Triangles by GL's rules (strip joins of zero area are
// dropped); points/lines are ignored. An empty `a` becomes b. The result is indexed if either was.
// An attribute present on one side only is filled with GL's initial value (normal 0,0,1; colour
// white; texcoord 0,0). Clears a.id.
void append(Mesh& a, const Mesh& b);
// Applies a transform to positions and (inverse-transpose) to normals, renormalising them.
// A mirroring transform (negative determinant) also reverses the winding so fronts stay outside
// (for TriangleStrip this prepends one duplicate vertex). Clears m.id.
void transform(Mesh& m, const glm::mat4& xf);

}  // namespace lockstep::core::geometry
