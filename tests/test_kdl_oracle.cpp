// Orocos KDL as the oracle of the serial-chain kinematics: the same DH table
// built as a KDL chain must give the same end-effector position and 6 x n
// geometric Jacobian at random configurations within the joint limits.
#include "tvsolve/problems/serial_chain.hpp"

#include <catch2/catch.hpp>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

namespace {

using tvsolve::DHConvention;
using tvsolve::DHJoint;
using tvsolve::JointType;
using tvsolve::SerialChain;

KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

// KDL moves a segment's joint before its tip frame. A standard row's motion
// comes first (Rz(q) or Tz(q) then Frame::DH); a modified row's comes last
// (Frame::DH_Craig1989 then the joint), where Rz(q) and Tz(q) commute with its
// Rz(θ) Tz(d).
KDL::Chain kdl_chain(const SerialChain& chain) {
  KDL::Chain out;
  out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(chain.base())));
  for (const DHJoint& j : chain.joints()) {
    const KDL::Joint joint(j.type == JointType::Revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
    if (chain.convention() == DHConvention::Standard) {
      out.addSegment(KDL::Segment(joint, KDL::Frame::DH(j.a, j.alpha, j.d, j.theta)));
    } else {
      out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                  KDL::Frame::DH_Craig1989(j.a, j.alpha, j.d, j.theta)));
      out.addSegment(KDL::Segment(joint, KDL::Frame::Identity()));
    }
  }
  out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(chain.tool())));
  return out;
}

// Mixed revolute and prismatic joints, nonzero offsets, and base and tool
// frames: the paths the built-in arms leave unexercised.
SerialChain mixed_chain(DHConvention convention) {
  auto joint = [](JointType type, double a, double alpha, double d, double theta) {
    DHJoint j;
    j.type = type;
    j.a = a;
    j.alpha = alpha;
    j.d = d;
    j.theta = theta;
    j.lower = type == JointType::Revolute ? -3.0 : -0.4;
    j.upper = type == JointType::Revolute ? 3.0 : 0.4;
    return j;
  };
  std::vector<DHJoint> joints = {
      joint(JointType::Revolute, 0.1, 0.7, 0.3, 0.2),
      joint(JointType::Prismatic, 0.05, -1.2, 0.2, -0.4),
      joint(JointType::Revolute, 0.35, 0.0, -0.1, 0.5),
      joint(JointType::Revolute, -0.07, 1.5707963267948966, 0.25, 0.0),
      joint(JointType::Prismatic, 0.0, -0.3, 0.1, 1.0),
      joint(JointType::Revolute, 0.02, 0.9, 0.0, -0.8),
  };
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.3, -0.2, 0.672));
  base.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translate(Eigen::Vector3d(0.01, -0.03, 0.12));
  tool.rotate(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(0, 1, 1).normalized()));
  return SerialChain("mixed", convention, joints, base, tool);
}

void check_against_kdl(const SerialChain& chain) {
  const KDL::Chain reference = kdl_chain(chain);
  REQUIRE(static_cast<int>(reference.getNrOfJoints()) == chain.dof());
  KDL::ChainFkSolverPos_recursive kdl_fk(reference);
  KDL::ChainJntToJacSolver kdl_jacobian(reference);
  tvsolve::ChainWorkspace ws(chain);
  Eigen::MatrixXd J(6, chain.dof());
  KDL::JntArray q_kdl(chain.dof());
  KDL::Frame frame;
  KDL::Jacobian J_kdl(chain.dof());

  std::mt19937_64 rng(2024);
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  double worst_position = 0.0, worst_jacobian = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q(chain.dof());
    for (int i = 0; i < chain.dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    q_kdl.data = q;
    REQUIRE(kdl_fk.JntToCart(q_kdl, frame) >= 0);
    REQUIRE(kdl_jacobian.JntToJac(q_kdl, J_kdl) >= 0);

    tvsolve::forward_kinematics(chain, q, ws);
    tvsolve::geometric_jacobian(chain, ws, J);
    const Eigen::Vector3d p_kdl(frame.p.x(), frame.p.y(), frame.p.z());
    worst_position =
        std::max(worst_position, (ws.end_effector.translation() - p_kdl).cwiseAbs().maxCoeff());
    worst_jacobian = std::max(worst_jacobian, (J - J_kdl.data).cwiseAbs().maxCoeff());
  }
  INFO(chain.name() << ": worst position error " << worst_position << ", worst Jacobian error "
                    << worst_jacobian);
  CHECK(worst_position < 1e-12);
  CHECK(worst_jacobian < 1e-12);
}

}  // namespace

TEST_CASE("kdl oracle: PUMA 560 position and geometric Jacobian", "[kdl][robot]") {
  check_against_kdl(tvsolve::puma560());
}

TEST_CASE("kdl oracle: Panda position and geometric Jacobian", "[kdl][robot]") {
  check_against_kdl(tvsolve::panda());
}

TEST_CASE("kdl oracle: 5-joint redundant arm position and geometric Jacobian", "[kdl][robot]") {
  check_against_kdl(tvsolve::redundant5());
}

TEST_CASE("kdl oracle: mixed revolute and prismatic chain in standard DH", "[kdl][robot]") {
  check_against_kdl(mixed_chain(DHConvention::Standard));
}

TEST_CASE("kdl oracle: mixed revolute and prismatic chain in modified DH", "[kdl][robot]") {
  check_against_kdl(mixed_chain(DHConvention::Modified));
}

TEST_CASE("kdl oracle: the position Jacobian is the top of the geometric one", "[kdl][robot]") {
  const SerialChain chain = tvsolve::panda();
  tvsolve::ChainWorkspace ws(chain);
  tvsolve::forward_kinematics(chain, chain.home(), ws);
  Eigen::MatrixXd J6(6, chain.dof()), J3(3, chain.dof());
  tvsolve::geometric_jacobian(chain, ws, J6);
  tvsolve::position_jacobian(chain, ws, J3);
  CHECK((J6.topRows(3) - J3).cwiseAbs().maxCoeff() == 0.0);
}
