#pragma once
// Target shell meshes of the study (docs/meshing.md). Conventions: core/mesh.hpp.
//  - plate: side_m square in z = 0 centred on the origin, elements_per_side^2 structured quads.
//    Node sets: edge_xmin, edge_xmax, edge_ymin, edge_ymax, edge_all.
//  - half-ring: half cylinder of diameter_m, axial width width_m, axis parallel to y through
//    (0, 0, R), concave towards +z, crown at the origin; circumferential_elements x axial_elements
//    structured quads. Node sets: edge_end_a (straight end at theta = -90 deg, x < 0),
//    edge_end_b (theta = +90 deg), edge_side_a (curved edge at y = -w/2), edge_side_b (y = +w/2),
//    edge_all. Side impact: the ring is rotated about its axis so that the point at
//    side_angle_deg from the crown towards end_b lies at the origin, normal +z.
//  - both: probe_edge_middle (plate: middle of edge_xmin; ring: middle of edge_end_a),
//    probe_near / probe_far (boundary nodes nearest to / farthest from the impact point, the
//    origin; ties go to the lexicographically smallest (x, y, z)), one node each.
//  - symmetric part (make_target with a Symmetry): see below.
//  - quads counter-clockwise seen from the projectile side (+z at the impact point); fibre (0 deg)
//    per element: +x on the plate, circumferential (increasing theta) on the ring.
#include "core/case.hpp"
#include "core/mesh.hpp"

namespace si::meshing {

ShellMesh make_plate(const TargetConfig& cfg);
ShellMesh make_half_ring(const TargetConfig& cfg);
/// Dispatch on cfg.kind; rigid_plate gives an empty mesh (the Euler solver models it as a wall).
ShellMesh make_target(const TargetConfig& cfg);
/// The part of the target a symmetric model keeps: x >= 0 (half) or x, y >= 0 (quarter), with
/// the node sets restricted to it, "symmetry_x" (nodes on x = 0) and "symmetry_y" (y = 0), and
/// the probes of the whole mesh mirrored into it. InputError (field euler.symmetry) when a
/// symmetry plane is not a node line of the mesh (an odd element count across it).
ShellMesh make_target(const TargetConfig& cfg, Symmetry sym);

} // namespace si::meshing
