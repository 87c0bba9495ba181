// Per kernel and robot: the firmware's fixed point, the double twin (sim/model) and orocos-KDL.
// Names are <kernel>/<implementation>/<robot>. Each kernel starts from the joint state, so the
// joint transforms (the sines and cosines) are part of every kernel that needs them, as they are
// inside KDL's solvers:
//   fk            all link frames and the tool frame
//   fk_jacobian   FK + the tool Jacobian (fixed point and twin: base and tool axes; KDL: base)
//   rnea          g + C q̇ + M q̈ (rigid bodies)
//   crba          the rigid-body mass matrix (fixed point and twin add the armature diagonal)
//   minv_v        M⁻¹ v from a computed M: LDLᵀ factor + solve (KDL: its ldl_solver_eigen)
// minv_v times the same work for all three: M (and v) are computed per state before the timing,
// and every iteration factors M and solves once; no factor is reused across iterations (KDL's
// ldl_solver_eigen has no separate solve: it refactors on every call, so factor + solve is the
// only comparable unit). The fixed point does more inside that unit than the others: it
// equilibrates M (spd.hpp), checks every pivot against the near-singular floor, and keeps the
// solution in block floating point; KDL checks nothing (a non-SPD M gives a wrong x silently)
// and the twin only that each pivot is positive. v is the fixed point's own torque
// (inverse_dynamics) there and M q̈ in the others: the work does not depend on v's values.
// States are drawn once (fixed seed) within the joint, velocity and design acceleration ranges and
// cycled, so every iteration does real work on varying inputs.
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/utilities/ldl_solver_eigen.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "haptos/model/crba.hpp"
#include "haptos/model/forward_kinematics.hpp"
#include "haptos/model/jacobian.hpp"
#include "haptos/model/ldlt.hpp"
#include "haptos/model/load_robot.hpp"
#include "haptos/model/rnea.hpp"
#include "haptos/model/robot_data.hpp"
#include "haptos/robot/robot.hpp"
#include "kdl_oracle.hpp"

namespace {

namespace robot = haptos::robot;
namespace model = haptos::model;
namespace fx = haptos::fx;

constexpr std::size_t kStates = 256;  // a power of two: the index wraps with a mask
constexpr std::uint64_t kSeed = 20240603;

struct State {
  robot::JointArray<robot::QJointPos> q{};
  robot::JointArray<robot::QJointVel> qd{};
  robot::JointArray<robot::QJointAcc> qdd{};
  model::JointVector q_d;
  model::JointVector qd_d;
  model::JointVector qdd_d;
  KDL::JntArray q_k;
  KDL::JntArray qd_k;
  KDL::JntArray qdd_k;
};

struct Robot {
  const robot::RobotModel* fixed = nullptr;
  model::RobotModelD twin;
  haptos::robot::testing::KdlRobot kdl;
  std::vector<State> states;
};

template <typename QT>
QT draw(std::mt19937_64& rng, QT lo, QT hi) {
  return QT::from_double(
      std::uniform_real_distribution<double>(lo.to_double(), hi.to_double())(rng));
}

Robot make_robot(const robot::RobotModel& fixed) {
  const std::string drive = std::string(HAPTOS_MODELS_DIR) + "/" + fixed.name + ".drive.toml";
  Robot r{&fixed, model::load_robot(drive), haptos::robot::testing::make_kdl_robot(drive), {}};
  const std::size_t n = fixed.n_joints;
  const auto size = static_cast<Eigen::Index>(n);
  std::mt19937_64 rng(kSeed);
  for (std::size_t k = 0; k < kStates; ++k) {
    State s{{},
            {},
            {},
            model::JointVector(size),
            model::JointVector(size),
            model::JointVector(size),
            KDL::JntArray(static_cast<unsigned>(n)),
            KDL::JntArray(static_cast<unsigned>(n)),
            KDL::JntArray(static_cast<unsigned>(n))};
    for (std::size_t i = 0; i < n; ++i) {
      const robot::JointModel& j = fixed.joints[i];
      s.q[i] = draw(rng, j.q_min, j.q_max);
      s.qd[i] = draw(rng, -j.qd_max, j.qd_max);
      s.qdd[i] = draw(rng, -j.qdd_max, j.qdd_max);
      const auto e = static_cast<Eigen::Index>(i);
      const auto u = static_cast<unsigned>(i);
      s.q_d(e) = s.q_k(u) = s.q[i].to_double();
      s.qd_d(e) = s.qd_k(u) = s.qd[i].to_double();
      s.qdd_d(e) = s.qdd_k(u) = s.qdd[i].to_double();
    }
    r.states.push_back(s);
  }
  return r;
}

const State& next(const Robot& r, std::size_t& k) {
  return r.states[k++ & (kStates - 1)];
}

void set_fixed(robot::RobotData& data, const State& s) {
  data.q = s.q;
  data.qd = s.qd;
  data.qdd = s.qdd;
}

const robot::DynamicsTerms kRigid{true, true, true, false, false, false};

// Per state: M and the torques tau = M q̈ + ... (the right-hand side of minv_v), untimed.
std::vector<robot::RobotData> mass_states(const Robot& r, const robot::RobotModel& fm) {
  std::vector<robot::RobotData> datas(kStates);
  for (std::size_t k = 0; k < kStates; ++k) {
    set_fixed(datas[k], r.states[k]);
    robot::joint_transforms(fm, datas[k]);
    robot::crba(fm, datas[k]);
    robot::inverse_dynamics(fm, datas[k]);
  }
  return datas;
}

void register_robot(const Robot& r) {
  const std::string name = r.fixed->name;
  const auto add = [&name](const std::string& kernel, const std::string& impl, auto fn) {
    benchmark::RegisterBenchmark((kernel + "/" + impl + "/" + name).c_str(), fn);
  };
  const robot::RobotModel& fm = *r.fixed;
  const model::RobotModelD& tm = r.twin;

  add("fk", "fixed", [&r, &fm](benchmark::State& st) {
    robot::RobotData data;
    std::size_t k = 0;
    for (auto _ : st) {
      set_fixed(data, next(r, k));
      robot::forward_kinematics(fm, data);
      benchmark::DoNotOptimize(data.T_base_tool);
    }
  });
  add("fk", "twin", [&r, &tm](benchmark::State& st) {
    model::RobotDataD data = model::make_data(tm);
    std::size_t k = 0;
    for (auto _ : st) {
      model::forward_kinematics(tm, data, next(r, k).q_d);
      benchmark::DoNotOptimize(data.T_base_tool);
    }
  });
  add("fk", "kdl", [&r](benchmark::State& st) {
    KDL::ChainFkSolverPos_recursive fk(r.kdl.chain);
    KDL::Frame F;
    std::size_t k = 0;
    for (auto _ : st) {
      fk.JntToCart(next(r, k).q_k, F);
      benchmark::DoNotOptimize(F);
    }
  });

  add("fk_jacobian", "fixed", [&r, &fm](benchmark::State& st) {
    robot::RobotData data;
    std::size_t k = 0;
    for (auto _ : st) {
      set_fixed(data, next(r, k));
      robot::forward_kinematics(fm, data);
      robot::jacobians(fm, data);
      benchmark::DoNotOptimize(data.J_tool_tool);
    }
  });
  add("fk_jacobian", "twin", [&r, &tm](benchmark::State& st) {
    model::RobotDataD data = model::make_data(tm);
    std::size_t k = 0;
    for (auto _ : st) {
      model::jacobians(tm, data, next(r, k).q_d);
      benchmark::DoNotOptimize(data.J_tool_tool);
    }
  });
  add("fk_jacobian", "kdl", [&r](benchmark::State& st) {
    KDL::ChainFkSolverPos_recursive fk(r.kdl.chain);
    KDL::ChainJntToJacSolver jac(r.kdl.chain);
    KDL::Frame F;
    KDL::Jacobian J(r.kdl.chain.getNrOfJoints());
    std::size_t k = 0;
    for (auto _ : st) {
      const State& s = next(r, k);
      fk.JntToCart(s.q_k, F);
      jac.JntToJac(s.q_k, J);
      benchmark::DoNotOptimize(J.data);
    }
  });

  add("rnea", "fixed", [&r, &fm](benchmark::State& st) {
    robot::RobotData data;
    std::size_t k = 0;
    for (auto _ : st) {
      set_fixed(data, next(r, k));
      robot::joint_transforms(fm, data);
      robot::rnea(fm, data, kRigid, data.tau_Nm);
      benchmark::DoNotOptimize(data.tau_Nm);
    }
  });
  add("rnea", "twin", [&r, &tm](benchmark::State& st) {
    model::RobotDataD data = model::make_data(tm);
    std::size_t k = 0;
    for (auto _ : st) {
      const State& s = next(r, k);
      model::rnea(tm, data, s.q_d, s.qd_d, s.qdd_d, tm.g_base_m_per_s2, data.tau_Nm);
      benchmark::DoNotOptimize(data.tau_Nm);
    }
  });
  add("rnea", "kdl", [&r](benchmark::State& st) {
    KDL::ChainIdSolver_RNE id(r.kdl.chain, r.kdl.gravity);
    KDL::JntArray tau(r.kdl.chain.getNrOfJoints());
    KDL::Wrenches f_ext(r.kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
    std::size_t k = 0;
    for (auto _ : st) {
      const State& s = next(r, k);
      id.CartToJnt(s.q_k, s.qd_k, s.qdd_k, f_ext, tau);
      benchmark::DoNotOptimize(tau.data);
    }
  });

  add("crba", "fixed", [&r, &fm](benchmark::State& st) {
    robot::RobotData data;
    std::size_t k = 0;
    for (auto _ : st) {
      set_fixed(data, next(r, k));
      robot::joint_transforms(fm, data);
      robot::crba(fm, data);
      benchmark::DoNotOptimize(data.M_kg_m2);
    }
  });
  add("crba", "twin", [&r, &tm](benchmark::State& st) {
    model::RobotDataD data = model::make_data(tm);
    std::size_t k = 0;
    for (auto _ : st) {
      model::crba(tm, data, next(r, k).q_d);
      benchmark::DoNotOptimize(data.M_kg_m2);
    }
  });
  add("crba", "kdl", [&r](benchmark::State& st) {
    KDL::ChainDynParam dyn(r.kdl.chain, r.kdl.gravity);
    KDL::JntSpaceInertiaMatrix M(r.kdl.chain.getNrOfJoints());
    std::size_t k = 0;
    for (auto _ : st) {
      dyn.JntToMass(next(r, k).q_k, M);
      benchmark::DoNotOptimize(M.data);
    }
  });

  // M⁻¹ v: the matrices are computed once per state outside the timing; v = M q̈ - like torques.
  add("minv_v", "fixed", [&r, &fm](benchmark::State& st) {
    std::vector<robot::RobotData> datas = mass_states(r, fm);
    robot::JointArray<robot::QJointAcc> x{};
    std::size_t k = 0;
    for (auto _ : st) {
      robot::RobotData& d = datas[k++ & (kStates - 1)];
      robot::mass_factor(fm, d);
      robot::joint_acceleration(fm, d, d.tau_Nm, x);
      benchmark::DoNotOptimize(x);
    }
  });
  // The previous kernel, beside it: ldlt.hpp's per-row exponents and block floating point solve
  // (what mass_factor and mass_solve ran before fx/ldlt_shared.hpp), on the same states.
  add("minv_v", "fixed_rowexp", [&r, &fm](benchmark::State& st) {
    std::vector<robot::RobotData> datas = mass_states(r, fm);
    robot::JointArray<robot::QJointAcc> x{};
    std::size_t k = 0;
    const bool six = fm.n_joints == robot::kArmJoints;
    for (auto _ : st) {
      robot::RobotData& d = datas[k++ & (kStates - 1)];
      if (six) {
        static_cast<void>(fx::ldlt_factor_leading(d.M_kg_m2, fx::Dim<robot::kArmJoints>{},
                                                  d.M_ldlt));
        static_cast<void>(fx::ldlt_solve(d.M_ldlt, d.tau_Nm, fx::Dim<robot::kArmJoints>{}, x));
      } else {
        static_cast<void>(fx::ldlt_factor_leading(d.M_kg_m2,
                                                  fx::Dim<robot::kPositionerJoints>{}, d.M_ldlt));
        static_cast<void>(
            fx::ldlt_solve(d.M_ldlt, d.tau_Nm, fx::Dim<robot::kPositionerJoints>{}, x));
      }
      benchmark::DoNotOptimize(x);
    }
  });
  add("minv_v", "twin", [&r, &tm](benchmark::State& st) {
    std::vector<model::RobotDataD> datas(kStates, model::make_data(tm));
    std::vector<model::JointVector> v(kStates);
    for (std::size_t k = 0; k < kStates; ++k) {
      const State& s = r.states[k];
      model::crba(tm, datas[k], s.q_d);
      v[k] = datas[k].M_kg_m2 * s.qdd_d;
    }
    model::JointVector x(tm.n_joints);
    std::size_t k = 0;
    for (auto _ : st) {
      const std::size_t i = k++ & (kStates - 1);
      benchmark::DoNotOptimize(model::ldlt_factor(tm, datas[i]));
      model::ldlt_solve(tm, datas[i], v[i], x);
      benchmark::DoNotOptimize(x);
    }
  });
  add("minv_v", "kdl", [&r](benchmark::State& st) {
    const auto n = static_cast<Eigen::Index>(r.kdl.chain.getNrOfJoints());
    KDL::ChainDynParam dyn(r.kdl.chain, r.kdl.gravity);
    std::vector<Eigen::MatrixXd> M(kStates);
    std::vector<Eigen::VectorXd> v(kStates);
    KDL::JntSpaceInertiaMatrix Mk(static_cast<unsigned>(n));
    for (std::size_t k = 0; k < kStates; ++k) {
      dyn.JntToMass(r.states[k].q_k, Mk);
      M[k] = Mk.data;
      v[k] = M[k] * r.states[k].qdd_k.data;
    }
    Eigen::MatrixXd L(n, n);
    Eigen::VectorXd D(n);
    Eigen::VectorXd tmp(n);
    Eigen::VectorXd x(n);
    std::size_t k = 0;
    for (auto _ : st) {
      const std::size_t i = k++ & (kStates - 1);
      KDL::ldl_solver_eigen(M[i], v[i], L, D, tmp, x);
      benchmark::DoNotOptimize(x.data());
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  static std::vector<Robot> robots;
  robots.reserve(robot::models::kAllModels.size());
  for (const robot::RobotModel* m : robot::models::kAllModels) {
    robots.push_back(make_robot(*m));
  }
  for (const Robot& r : robots) {
    register_robot(r);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
