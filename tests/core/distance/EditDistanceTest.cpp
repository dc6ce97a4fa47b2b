// The mesh edit distance's terms (thesis eqs. 4.1-4.3) on meshes small enough to count by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "core/distance/EditDistance.h"

namespace mvcs::core::distance {
namespace {

Mesh triangle(double dx = 0) {
  Mesh m;
  m.positions = {0 + dx, 0, 0, 1 + dx, 0, 0, 0 + dx, 1, 0};
  m.corner_vertices = {0, 1, 2};
  m.face_offsets = {0, 3};
  return m;
}

Correspondence identity(const Mesh& a, const Mesh& b) {
  Correspondence c;
  c.vertex_a_to_b = {0, 1, 2};
  c.vertex_b_to_a = {0, 1, 2};
  c.face_a_to_b = {0};
  c.face_b_to_a = {0};
  (void)a, (void)b;
  return c;
}

TEST(DistanceEditCost, TermsOfTheThesis) {
  EXPECT_DOUBLE_EQ(position_term(0), 0);
  EXPECT_DOUBLE_EQ(position_term(1), 0.5);
  EXPECT_DOUBLE_EQ(position_term(INFINITY), 1);
  EXPECT_DOUBLE_EQ(position_term(NAN), 1);
  EXPECT_DOUBLE_EQ(normal_term({0, 0, 1}, {0, 0, 1}), 0);
  EXPECT_DOUBLE_EQ(normal_term({0, 0, 1}, {1, 0, 0}), 1);
  EXPECT_DOUBLE_EQ(normal_term({0, 0, 1}, {0, 0, -1}), 2);
  EXPECT_DOUBLE_EQ(normal_term({0, 0, 0}, {0, 0, 0}), 0);  // two degenerate faces
  EXPECT_DOUBLE_EQ(normal_term({0, 0, 0}, {0, 0, 1}), 1);
  EXPECT_DOUBLE_EQ(adjacency_weight(1, 3), 0.5);
  EXPECT_DOUBLE_EQ(adjacency_weight(2, 2), 0);
  EXPECT_DOUBLE_EQ(adjacency_weight(0, 0), 0);
}

TEST(DistanceEditCost, IdenticalMeshesCostNothingAndUnmatchedOnesCostTheirElements) {
  Mesh a = triangle(), b = triangle();
  MeshGraph ga = build_mesh_graph(a), gb = build_mesh_graph(b);
  EXPECT_DOUBLE_EQ(unit_edge_scale(ga, gb), 3 / (2 + std::sqrt(2.0)));
  EditCost same = edit_cost(ga, gb, identity(a, b));
  EXPECT_EQ(same.total, 0);
  Correspondence none;
  none.vertex_a_to_b.assign(3, kUnmatched);
  none.vertex_b_to_a.assign(3, kUnmatched);
  none.face_a_to_b.assign(1, kUnmatched);
  none.face_b_to_a.assign(1, kUnmatched);
  EditCost c = edit_cost(ga, gb, none);
  EXPECT_DOUBLE_EQ(c.unmatched, 8);  // 3 vertices and 1 face on each side
  EXPECT_DOUBLE_EQ(c.geometric, 0);
  // Per side: 3 face-vertex and 3 vertex-vertex adjacencies, valences 3 and 3: 6 / 6.
  EXPECT_DOUBLE_EQ(c.adjacency, 2);
  EXPECT_DOUBLE_EQ(c.total, 10);
  EditDistanceOptions o;
  o.unmatched_weight = 0.5;
  EXPECT_DOUBLE_EQ(edit_cost(ga, gb, none, o).total, 6);
}

TEST(DistanceEditCost, AMovedMeshPaysThePositionTerm) {
  Mesh a = triangle(), b = triangle(1);  // moved by one unit along x
  MeshGraph ga = build_mesh_graph(a), gb = build_mesh_graph(b);
  EditCost c = edit_cost(ga, gb, identity(a, b));
  const double d = unit_edge_scale(ga, gb);  // one unit in unit-edge units
  EXPECT_EQ(c.unmatched, 0);
  EXPECT_DOUBLE_EQ(c.geometric, 4 * position_term(d));  // 3 vertices and the face
  EXPECT_NEAR(c.adjacency, 0, 1e-12);  // every distance within a mesh is the same (but for rounding)
}

}  // namespace
}  // namespace mvcs::core::distance
