// The distributed control blocks of the paper's Section 3 (docs/scenario.md, section 5) that
// combine the neighbours' information: SurfaceError (6), NeighborFeedforward and
// VirtualLaw (11) (DscFilter, KineticLaw and StatePredictor: kinetic_law_test.cpp). Expected values
// are computed here from the equations, with the rotation written out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "blocks/control/neighbor_feedforward.hpp"
#include "blocks/control/surface_error.hpp"
#include "blocks/control/virtual_law.hpp"
#include "framework/testing/block_harness.hpp"
#include "models/rotation.hpp"
#include "tests/blocks/block_test_util.hpp"

namespace flotilla::control_test {
namespace {

using Eigen::Vector3d;
using testing::BlockHarness;
using testing::expect_near;
using testing::feedthrough;
using testing::make_block;
using testing::nan_vector;

// R(psi) v and R(psi)^T v, written out: R = [[c, -s, 0], [s, c, 0], [0, 0, 1]].
Vector3d rotate(double psi, const Vector3d& v) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]};
}
Vector3d rotate_back(double psi, const Vector3d& v) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]};
}

Eigen::VectorXd stack(const std::vector<Vector3d>& parts) {
  Eigen::VectorXd out(3 * static_cast<Eigen::Index>(parts.size()));
  for (std::size_t j = 0; j < parts.size(); ++j) out.segment<3>(3 * static_cast<int>(j)) = parts[j];
  return out;
}

Eigen::MatrixXd rows(const std::vector<Vector3d>& parts) {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(parts.size()), 3);
  for (std::size_t j = 0; j < parts.size(); ++j)
    out.row(static_cast<Eigen::Index>(j)) = parts[j].transpose();
  return out;
}

// The scenario's formation offsets P_1 .. P_5 (index 0 unused).
std::vector<Vector3d> offsets() {
  const double pi = std::numbers::pi;
  return {Vector3d::Zero(),
          {-1.0, 0.0, 0.0},
          {-std::cos(2 * pi / 5), std::sin(2 * pi / 5), 0.0},
          {-std::cos(2 * pi / 5), -std::sin(2 * pi / 5), 0.0},
          {std::cos(pi / 5), std::sin(pi / 5), 0.0},
          {std::cos(pi / 5), -std::sin(pi / 5), 0.0}};
}

TEST(Rotation, MatchesTheKinematics) {
  const Eigen::Matrix3d R = models::rotation(0.7);
  const Vector3d v(0.4, -1.3, 0.25);
  expect_near(R * v, rotate(0.7, v), 1e-15);
  expect_near(R.transpose() * v, rotate_back(0.7, v), 1e-15);
}

// ---------------------------------------------------------------------------------------
// SurfaceError (6)

TEST(SurfaceError, VesselOneHasNeighbourTwoOnly) {
  const auto P = offsets();
  blocks::SurfaceError block(Eigen::VectorXd::Ones(1), 0.0, P[1], rows({P[2]}));
  ASSERT_EQ(block.input_ports().size(), 3u);
  EXPECT_EQ(block.input_ports()[0].name, "eta");
  EXPECT_EQ(block.input_ports()[1].name, "neighbors");
  EXPECT_EQ(block.input_ports()[1].width, 3);
  EXPECT_EQ(block.input_ports()[2].name, "eta0");
  EXPECT_EQ(block.eta0_input(), 2);
  ASSERT_EQ(block.output_ports().size(), 1u);
  EXPECT_EQ(block.output_ports()[0].name, "z1");
  EXPECT_EQ(block.output_ports()[0].width, 3);
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  EXPECT_EQ(block.continuous_state_size(), 0);

  const Vector3d eta1(-1.4, 0.6, 0.7), eta2(-0.1, 0.7, -0.4), eta0(0.3, -0.2, 0.15);
  BlockHarness h(block);
  h.set_input("eta", eta1);
  h.set_input("neighbors", eta2);
  h.set_input("eta0", eta0);
  // a_12 = 1, a_10 = 0: z_11 = R_1^T (eta_1 - P_1 - eta_2 + P_2)
  const Vector3d expected = rotate_back(0.7, eta1 - P[1] - eta2 + P[2]);
  expect_near(h.output("z1"), expected, 1e-14);
  EXPECT_GT(expected.cwiseAbs().minCoeff(), 0.05);  // a non-trivial case
}

TEST(SurfaceError, VesselTwoHasTheLeaderOnly) {
  const auto P = offsets();
  blocks::SurfaceError block(Eigen::VectorXd(0), 1.0, P[2], Eigen::MatrixXd(0, 3));
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "eta");
  EXPECT_EQ(block.input_ports()[1].name, "eta0");
  EXPECT_EQ(block.eta0_input(), 1);
  EXPECT_EQ(block.neighbor_count(), 0);

  const Vector3d eta2(0.2, 1.1, -0.35), eta0(-0.6, 0.4, 0.5);
  BlockHarness h(block);
  h.set_input("eta", eta2);
  h.set_input("eta0", eta0);
  const Vector3d expected = rotate_back(-0.35, eta2 - P[2] - eta0);
  expect_near(h.output("z1"), expected, 1e-14);
  EXPECT_GT(expected.cwiseAbs().minCoeff(), 0.05);
}

TEST(SurfaceError, TwoNeighboursAndTheLeader) {
  const Vector3d Pi(0.5, -0.8, 0.1), Pj(-0.3, 0.4, 0.0), Pk(1.2, 0.9, -0.2);
  Eigen::VectorXd a(2);
  a << 1.0, 0.5;
  const double a0 = 2.0;
  blocks::SurfaceError block(a, a0, Pi, rows({Pj, Pk}));
  EXPECT_EQ(block.input_ports()[1].width, 6);
  const Vector3d eta(1.3, -0.9, 2.4), etaj(-0.7, 0.2, -1.1), etak(0.8, 1.5, 0.6),
      eta0(0.1, -0.3, 1.9);
  BlockHarness h(block);
  h.set_input("eta", eta);
  h.set_input("neighbors", stack({etaj, etak}));
  h.set_input("eta0", eta0);
  const Vector3d bracket =
      1.0 * (eta - Pi - etaj + Pj) + 0.5 * (eta - Pi - etak + Pk) + 2.0 * (eta - Pi - eta0);
  expect_near(h.output("z1"), rotate_back(2.4, bracket), 1e-14);
}

TEST(SurfaceError, VanishesInFormation) {
  // The scenario's graph: a_12 = a_32 = a_41 = a_53 = 1, a_20 = 1.
  const auto P = offsets();
  const Vector3d eta0(2.3, -1.7, 0.9);
  std::vector<Vector3d> eta(6);
  for (int i = 1; i <= 5; ++i) eta[i] = eta0 + P[i];  // every vessel at leader + offset
  struct Vessel {
    int i;
    int neighbour;  // 0: none
    double a0;
  };
  for (const Vessel v : {Vessel{1, 2, 0.0}, Vessel{2, 0, 1.0}, Vessel{3, 2, 0.0}, Vessel{4, 1, 0.0},
                         Vessel{5, 3, 0.0}}) {
    SCOPED_TRACE(v.i);
    const bool has = v.neighbour != 0;
    blocks::SurfaceError block(has ? Eigen::VectorXd::Ones(1) : Eigen::VectorXd(0), v.a0, P[v.i],
                               has ? rows({P[v.neighbour]}) : Eigen::MatrixXd(0, 3));
    BlockHarness h(block);
    h.set_input("eta", eta[v.i]);
    if (has) h.set_input("neighbors", eta[v.neighbour]);
    h.set_input("eta0", eta0);
    expect_near(h.output("z1"), Vector3d::Zero(), 1e-14);
  }
}

TEST(SurfaceError, RejectsBadWeightsAndShapes) {
  const Vector3d P(1.0, 2.0, 0.0);
  EXPECT_DIAGRAM_ERROR(blocks::SurfaceError s(Eigen::VectorXd::Constant(1, -1.0), 1.0, P,
                                              Eigen::MatrixXd::Zero(1, 3)),
                       "a[0] must be a number >= 0, got -1");
  EXPECT_DIAGRAM_ERROR(blocks::SurfaceError s(Eigen::VectorXd(0), -0.5, P, Eigen::MatrixXd(0, 3)),
                       "a0 must be a number >= 0, got -0.5");
  EXPECT_DIAGRAM_ERROR(blocks::SurfaceError s(Eigen::VectorXd(0), 0.0, P, Eigen::MatrixXd(0, 3)),
                       "the vessel receives no information");
  EXPECT_DIAGRAM_ERROR(
      blocks::SurfaceError s(Eigen::VectorXd::Ones(2), 0.0, P, Eigen::MatrixXd::Zero(1, 3)),
      "neighbor_offsets must be 2x3 (one row P_j per weight in a), got 1x3");
}

TEST(SurfaceError, Registry) {
  const Json vessel1 = {{"a", {1.0}},
                        {"a0", 0.0},
                        {"offset", {-1.0, 0.0, 0.0}},
                        {"neighbor_offsets", {{-0.3, 0.95, 0.0}}}};
  auto block = make_block("SurfaceError", vessel1);
  ASSERT_EQ(block->input_ports().size(), 3u);
  EXPECT_EQ(block->input_index("eta"), blocks::SurfaceError::kEta);
  EXPECT_EQ(block->input_index("neighbors"), blocks::SurfaceError::kNeighbors);
  EXPECT_EQ(block->input_index("eta0"), 2);
  EXPECT_EQ(block->output_index("z1"), blocks::SurfaceError::kZ1);
  for (const auto& port : block->input_ports()) EXPECT_EQ(port.width, 3) << port.name;
  BlockHarness h(*block);
  const Vector3d eta(-1.5, 0.3, -0.6), eta2(-0.2, 1.1, 0.3);
  h.set_input("eta", eta);
  h.set_input("neighbors", eta2);
  h.set_input("eta0", Vector3d(0.4, 0.5, 0.6));
  expect_near(h.output("z1"),
              rotate_back(-0.6, eta - Vector3d(-1.0, 0.0, 0.0) - eta2 + Vector3d(-0.3, 0.95, 0.0)),
              1e-14);

  auto leader_only = make_block("SurfaceError",
                                {{"a", Json::array()}, {"a0", 1.0}, {"offset", {-0.3, 0.95, 0.0}}});
  ASSERT_EQ(leader_only->input_ports().size(), 2u);
  EXPECT_EQ(leader_only->input_index("neighbors"), -1);
  EXPECT_EQ(leader_only->input_index("eta0"), 1);

  auto two = make_block("SurfaceError", {{"a", {1.0, 1.0}},
                                         {"a0", 0.0},
                                         {"offset", {0.0, 0.0, 0.0}},
                                         {"neighbor_offsets", {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}}});
  EXPECT_EQ(two->input_ports()[1].width, 6);

  Json short_offset = vessel1;
  short_offset["offset"] = {1.0, 2.0};
  EXPECT_DIAGRAM_ERROR(make_block("SurfaceError", short_offset),
                       "test.json: /blocks/0/params/offset: expected 3 numbers, got 2");
  Json extra_row = vessel1;
  extra_row["neighbor_offsets"] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  EXPECT_DIAGRAM_ERROR(make_block("SurfaceError", extra_row),
                       "test.json: /blocks/0/params/neighbor_offsets: expected a 1x3 matrix, "
                       "got 2x3");
  Json offsets_without_neighbours = vessel1;
  offsets_without_neighbours["a"] = Json::array();
  EXPECT_DIAGRAM_ERROR(make_block("SurfaceError", offsets_without_neighbours),
                       "test.json: /blocks/0/params/neighbor_offsets: not allowed without "
                       "neighbours");
  Json negative = vessel1;
  negative["a"] = {-1.0};
  EXPECT_DIAGRAM_ERROR(make_block("SurfaceError", negative),
                       "test.json: /blocks/0/params: SurfaceError: a[0] must be a number >= 0");
  Json missing = vessel1;
  missing.erase("neighbor_offsets");
  EXPECT_DIAGRAM_ERROR(make_block("SurfaceError", missing), "missing parameter 'neighbor_offsets'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("SurfaceError", vessel1);
}

// ---------------------------------------------------------------------------------------
// NeighborFeedforward and VirtualLaw (11)

TEST(NeighborFeedforward, VesselOneRotatesItsNeighboursVelocity) {
  blocks::NeighborFeedforward block(Eigen::VectorXd::Ones(1), 0.0);
  ASSERT_EQ(block.input_ports().size(), 4u);
  const std::vector<std::string> names = {"eta", "neighbor_etas", "neighbor_nus", "eta0_dot"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(block.input_ports()[k].name, names[k]);
    EXPECT_EQ(block.input_ports()[k].width, 3);
  }
  EXPECT_EQ(block.eta0_dot_input(), 3);
  EXPECT_EQ(block.output_ports()[0].name, "v");
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));

  const double psi1 = 0.8, psi2 = -0.45;
  const Vector3d nu2(0.35, -0.12, 0.07);
  BlockHarness h(block);
  h.set_input("eta", Vector3d(-1.2, 0.4, psi1));
  h.set_input("neighbor_etas", Vector3d(-0.3, 1.0, psi2));
  h.set_input("neighbor_nus", nu2);
  h.set_input("eta0_dot", Vector3d(0.4, 0.1, 0.1));
  // v = R_1^T R_2 nu_2 (a_10 = 0)
  expect_near(h.output("v"), rotate_back(psi1, rotate(psi2, nu2)), 1e-15);
}

TEST(NeighborFeedforward, VesselTwoRotatesTheLeadersVelocity) {
  blocks::NeighborFeedforward block(Eigen::VectorXd(0), 1.0);
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "eta");
  EXPECT_EQ(block.input_ports()[1].name, "eta0_dot");
  EXPECT_EQ(block.eta0_dot_input(), 1);
  const Vector3d eta0_dot(0.4 * std::cos(0.3), 0.4 * std::sin(0.3), 0.1);
  BlockHarness h(block);
  h.set_input("eta", Vector3d(0.2, 0.9, -0.6));
  h.set_input("eta0_dot", eta0_dot);
  expect_near(h.output("v"), rotate_back(-0.6, eta0_dot), 1e-15);
}

TEST(NeighborFeedforward, TwoNeighboursAndTheLeader) {
  Eigen::VectorXd a(2);
  a << 0.5, 2.0;
  blocks::NeighborFeedforward block(std::move(a), 1.5);
  EXPECT_EQ(block.input_ports()[1].width, 6);
  EXPECT_EQ(block.input_ports()[2].width, 6);
  const double psi = 1.9, psij = -0.7, psik = 0.35;
  const Vector3d nuj(0.3, -0.2, 0.05), nuk(-0.15, 0.4, -0.08), eta0_dot(0.2, -0.35, 0.1);
  BlockHarness h(block);
  h.set_input("eta", Vector3d(0.5, -0.5, psi));
  h.set_input("neighbor_etas", stack({Vector3d(1.0, 2.0, psij), Vector3d(-1.0, 0.5, psik)}));
  h.set_input("neighbor_nus", stack({nuj, nuk}));
  h.set_input("eta0_dot", eta0_dot);
  const Vector3d expected = 0.5 * rotate_back(psi, rotate(psij, nuj)) +
                            2.0 * rotate_back(psi, rotate(psik, nuk)) +
                            1.5 * rotate_back(psi, eta0_dot);
  expect_near(h.output("v"), expected, 1e-15);
}

TEST(NeighborFeedforward, Registry) {
  auto block = make_block("NeighborFeedforward", {{"a", {1.0}}, {"a0", 0.0}});
  EXPECT_EQ(block->input_index("eta"), blocks::NeighborFeedforward::kEta);
  EXPECT_EQ(block->input_index("neighbor_etas"), blocks::NeighborFeedforward::kNeighborEtas);
  EXPECT_EQ(block->input_index("neighbor_nus"), blocks::NeighborFeedforward::kNeighborNus);
  EXPECT_EQ(block->input_index("eta0_dot"), 3);
  EXPECT_EQ(block->output_index("v"), blocks::NeighborFeedforward::kV);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  auto leader = make_block("NeighborFeedforward", {{"a", Json::array()}, {"a0", 1.0}});
  EXPECT_EQ(leader->input_ports().size(), 2u);
  EXPECT_EQ(leader->input_index("eta0_dot"), 1);
  auto two = make_block("NeighborFeedforward", {{"a", {1.0, 1.0}}, {"a0", 1.0}});
  EXPECT_EQ(two->input_ports()[2].width, 6);
  EXPECT_DIAGRAM_ERROR(make_block("NeighborFeedforward", {{"a", {"x"}}, {"a0", 1.0}}),
                       "test.json: /blocks/0/params/a/0: expected a number");
  EXPECT_DIAGRAM_ERROR(make_block("NeighborFeedforward", {{"a", Json::array()}, {"a0", 0.0}}),
                       "test.json: /blocks/0/params: NeighborFeedforward: the vessel receives no "
                       "information");
  EXPECT_DIAGRAM_ERROR(make_block("NeighborFeedforward", {{"a", {1.0}}}), "missing parameter 'a0'");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("NeighborFeedforward", Json({{"a", {1.0}}, {"a0", 0.0}}));
}

TEST(VirtualLaw, MatchesEquation11) {
  const Vector3d k1(2.0, 3.5, 0.75);
  blocks::VirtualLaw block(k1, 2.0);
  ASSERT_EQ(block.input_ports().size(), 2u);
  EXPECT_EQ(block.input_ports()[0].name, "z1");
  EXPECT_EQ(block.input_ports()[1].name, "feedforward");
  EXPECT_EQ(block.output_ports()[0].name, "alpha");
  EXPECT_TRUE(testing::has_feedthrough(block.output_ports()[0]));
  const Vector3d z1(0.3, -0.45, 0.12), ff(0.25, 0.08, -0.1);
  BlockHarness h(block);
  h.set_input("z1", z1);
  h.set_input("feedforward", ff);
  const Vector3d expected((-2.0 * 0.3 + 0.25) / 2.0, (3.5 * 0.45 + 0.08) / 2.0,
                          (-0.75 * 0.12 - 0.1) / 2.0);
  expect_near(h.output("alpha"), expected, 1e-15);
}

TEST(VirtualLaw, Registry) {
  auto block = make_block("VirtualLaw", {{"k1", 2.0}, {"a_d", 1.0}});
  EXPECT_EQ(block->input_index("z1"), blocks::VirtualLaw::kZ1);
  EXPECT_EQ(block->input_index("feedforward"), blocks::VirtualLaw::kFeedforward);
  EXPECT_EQ(block->output_index("alpha"), blocks::VirtualLaw::kAlpha);
  BlockHarness h(*block);
  h.set_input("z1", Vector3d(0.1, -0.2, 0.3));
  h.set_input("feedforward", Vector3d(1.0, 2.0, -3.0));
  expect_near(h.output("alpha"), Vector3d(0.8, 2.4, -3.6), 1e-15);
  EXPECT_DIAGRAM_ERROR(make_block("VirtualLaw", {{"k1", {2.0, 2.0}}, {"a_d", 1.0}}),
                       "test.json: /blocks/0/params/k1: expected 3 numbers, got 2");
  EXPECT_DIAGRAM_ERROR(make_block("VirtualLaw", {{"k1", 2.0}, {"a_d", 0.0}}),
                       "test.json: /blocks/0/params: VirtualLaw: a_d must be a positive number, "
                       "got 0");
  EXPECT_DIAGRAM_ERROR(make_block("VirtualLaw", {{"k1", {2.0, -1.0, 2.0}}, {"a_d", 1.0}}),
                       "VirtualLaw: k1[1] must be a positive number, got -1");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("VirtualLaw", Json({{"k1", 2.0}, {"a_d", 1.0}}));
}

}  // namespace
}  // namespace flotilla::control_test
