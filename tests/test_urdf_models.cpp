// The URDF layer against two oracles: the shipped models' forward kinematics
// and Jacobians equal Orocos KDL's, its Chain built by hand from the same
// urdfdom model (kdl_urdf_chain.hpp; kdl_parser is not used), and for PUMA 560, Panda and UR5 the
// DH chains' (problems/robots), at 1000 random configurations each, to 1e-12.
#include "tvsolve/problems/joint_chain.hpp"
#include "tvsolve/problems/serial_chain.hpp"
#include "tvsolve/problems/urdf.hpp"

#include "kdl_urdf_chain.hpp"

#include "urdf_model_file.hpp"

#include <catch2/catch.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using namespace tvsolve;

using tvsolve_test::model_file;

using tvsolve_test::kdl_chain;

Eigen::VectorXd random_within_limits(std::mt19937_64& rng, const JointChain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    const ChainJoint& j = chain.joints()[static_cast<std::size_t>(i)];
    const double lo = std::isfinite(j.lower) ? j.lower : -M_PI;
    const double hi = std::isfinite(j.upper) ? j.upper : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

struct Worst {
  double position = 0, rotation = 0, jacobian = 0;
};

Worst against_kdl(const std::string& name, const std::string& base, const std::string& tip) {
  const JointChain chain = read_urdf_chain(model_file(name), base, tip);
  const KDL::Chain kdl = kdl_chain(model_file(name), base, tip);
  REQUIRE(static_cast<int>(kdl.getNrOfJoints()) == chain.dof());
  KDL::ChainFkSolverPos_recursive fk(kdl);
  KDL::ChainJntToJacSolver jac(kdl);
  std::mt19937_64 rng(24);
  Worst worst;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q = random_within_limits(rng, chain);
    KDL::JntArray qk(static_cast<unsigned>(chain.dof()));
    qk.data = q;
    KDL::Frame frame;
    KDL::Jacobian J(static_cast<unsigned>(chain.dof()));
    REQUIRE(fk.JntToCart(qk, frame) >= 0);
    REQUIRE(jac.JntToJac(qk, J) >= 0);
    const Eigen::Isometry3d pose = end_effector_pose(chain, q);
    const Eigen::MatrixXd ours = geometric_jacobian(chain, q);
    for (int r = 0; r < 3; ++r) {
      worst.position = std::max(worst.position, std::abs(pose.translation()[r] - frame.p(r)));
      for (int c = 0; c < 3; ++c)
        worst.rotation = std::max(worst.rotation, std::abs(pose.linear()(r, c) - frame.M(r, c)));
    }
    worst.jacobian = std::max(worst.jacobian, (ours - J.data).cwiseAbs().maxCoeff());
  }
  return worst;
}

Worst against_dh(const JointChain& urdf, const SerialChain& dh) {
  REQUIRE(urdf.dof() == dh.dof());
  std::mt19937_64 rng(560);
  ChainWorkspace ws(dh);
  Eigen::MatrixXd Jdh(6, dh.dof());
  Worst worst;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q = random_within_limits(rng, urdf);
    forward_kinematics(dh, q, ws);
    geometric_jacobian(dh, ws, Jdh);
    const Eigen::Isometry3d pose = end_effector_pose(urdf, q);
    worst.position = std::max(
        worst.position, (pose.translation() - ws.end_effector.translation()).cwiseAbs().maxCoeff());
    worst.rotation = std::max(worst.rotation,
                              (pose.linear() - ws.end_effector.linear()).cwiseAbs().maxCoeff());
    worst.jacobian =
        std::max(worst.jacobian, (geometric_jacobian(urdf, q) - Jdh).cwiseAbs().maxCoeff());
  }
  return worst;
}

// The UR5's CB3 table (docs/robots.md), as a DH chain: the oracle of models/ur5.urdf.
SerialChain ur5_dh() {
  const double pi = M_PI, lim = 2 * M_PI;
  return SerialChain("ur5", DHConvention::Standard,
                     {revolute(0, pi / 2, 0.089159, -lim, lim), revolute(-0.425, 0, 0, -lim, lim),
                      revolute(-0.39225, 0, 0, -lim, lim), revolute(0, pi / 2, 0.10915, -lim, lim),
                      revolute(0, -pi / 2, 0.09465, -lim, lim), revolute(0, 0, 0.0823, -lim, lim)});
}

}  // namespace

TEST_CASE("urdf models: forward kinematics and Jacobian equal KDL's at 1000 configurations",
          "[urdf]") {
  struct Model {
    const char* name;
    const char* tip;
    int dof;
  };
  for (const Model& m : {Model{"puma560", "tool0", 6}, Model{"panda", "panda_link8", 7},
                         Model{"ur5", "tool0", 6}, Model{"iiwa7", "tool0", 7}}) {
    INFO(m.name);
    CHECK(read_urdf_chain(model_file(m.name)).dof() == m.dof);
    const Worst w = against_kdl(m.name, "base_link", m.tip);
    CHECK(w.position < 1e-12);
    CHECK(w.rotation < 1e-12);
    CHECK(w.jacobian < 1e-12);
  }
}

TEST_CASE("urdf models: PUMA 560, Panda and UR5 equal their DH chains, limits included",
          "[urdf]") {
  const std::pair<std::string, SerialChain> pairs[] = {
      {"puma560", puma560()}, {"panda", panda()}, {"ur5", ur5_dh()}};
  for (const auto& [name, dh] : pairs) {
    INFO(name);
    const JointChain urdf = read_urdf_chain(model_file(name));
    const Worst w = against_dh(urdf, dh);
    CHECK(w.position < 1e-12);
    CHECK(w.rotation < 1e-12);
    CHECK(w.jacobian < 1e-12);
    CHECK((urdf.lower_limits() - dh.lower_limits()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK((urdf.upper_limits() - dh.upper_limits()).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("urdf models: the iiwa 7 stands straight at zero, 1.266 m to the flange", "[urdf]") {
  const JointChain iiwa = read_urdf_chain(model_file("iiwa7"));
  const Eigen::Isometry3d tip = end_effector_pose(iiwa, Eigen::VectorXd::Zero(7));
  CHECK((tip.translation() - Eigen::Vector3d(0, 0, 0.34 + 0.4 + 0.4 + 0.126)).norm() < 1e-15);
  CHECK(iiwa.upper_limits()[6] == Approx(175 * M_PI / 180).epsilon(1e-15));
  // A2 bent by pi/2 lays the arm along x: the other offsets swing with it.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = M_PI / 2;
  CHECK((end_effector_pose(iiwa, q).translation() - Eigen::Vector3d(0.926, 0, 0.34)).norm() < 1e-12);
}
