// The HalfCheetah MJCF compiles, under Debian's MuJoCo 2.2.2, to the published model: sizes,
// body masses (../shared/specs/envs.md, "HalfCheetah-v4": Gymnasium's half_cheetah.xml loaded
// in MuJoCo 2.2.2), joints, motors and solver settings.
#include "core/envs/half_cheetah_model.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <string>

namespace swarm::core::envs {
namespace {

int Id(const mjModel& m, mjtObj type, const char* name) {
  const int id = mj_name2id(&m, type, name);
  EXPECT_GE(id, 0) << name;
  return id;
}

TEST(HalfCheetahModelTest, HasThePublishedSizesTimestepAndSolver) {
  const std::shared_ptr<const mjModel> model = CompileHalfCheetahModel();
  const mjModel& m = *model;
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 9);
  EXPECT_EQ(m.nu, 6);
  EXPECT_EQ(m.nbody, 8);  // world + 7
  EXPECT_EQ(m.opt.timestep, 0.01);
  EXPECT_EQ(m.opt.gravity[0], 0.0);
  EXPECT_EQ(m.opt.gravity[2], -9.81);
  EXPECT_EQ(m.opt.integrator, mjINT_EULER);
  EXPECT_EQ(m.opt.solver, mjSOL_NEWTON);
  EXPECT_EQ(m.opt.iterations, 100);
  EXPECT_EQ(m.opt.tolerance, 1e-8);
  EXPECT_EQ(m.opt.cone, mjCONE_PYRAMIDAL);
  for (int i = 0; i < m.nq; ++i) EXPECT_EQ(m.qpos0[i], 0.0) << i;
}

TEST(HalfCheetahModelTest, BodyMassesMatchThePublishedModelAndSumToFourteen) {
  const std::shared_ptr<const mjModel> model = CompileHalfCheetahModel();
  const mjModel& m = *model;
  struct Mass {
    const char* body;
    double kg;  // envs.md, 4 decimals
  };
  const std::array<Mass, 7> published{{{"torso", 6.2502},
                                       {"bthigh", 1.5435},
                                       {"bshin", 1.5874},
                                       {"bfoot", 1.0954},
                                       {"fthigh", 1.4381},
                                       {"fshin", 1.2008},
                                       {"ffoot", 0.8845}}};
  double total = 0.0;
  for (const Mass& p : published) {
    const double kg = m.body_mass[Id(m, mjOBJ_BODY, p.body)];
    EXPECT_NEAR(kg, p.kg, 5.1e-5) << p.body;
    total += kg;
  }
  EXPECT_NEAR(total, 14.0, 1e-9);
}

TEST(HalfCheetahModelTest, JointsAndMotorsHaveThePublishedParameters) {
  const std::shared_ptr<const mjModel> model = CompileHalfCheetahModel();
  const mjModel& m = *model;
  struct Hinge {
    const char* name;
    double low, high, stiffness, damping, gear;
  };
  const std::array<Hinge, 6> hinges{{{"bthigh", -0.52, 1.05, 240, 6, 120},
                                     {"bshin", -0.785, 0.785, 180, 4.5, 90},
                                     {"bfoot", -0.4, 0.785, 120, 3, 60},
                                     {"fthigh", -1, 0.7, 180, 4.5, 120},
                                     {"fshin", -1.2, 0.87, 120, 3, 60},
                                     {"ffoot", -0.5, 0.5, 60, 1.5, 30}}};
  for (int k = 0; k < 6; ++k) {
    const Hinge& h = hinges[static_cast<std::size_t>(k)];
    const int j = Id(m, mjOBJ_JOINT, h.name);
    EXPECT_EQ(j, 3 + k) << h.name;  // qpos order: rootx, rootz, rooty, then the hinges
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE) << h.name;
    EXPECT_EQ(m.jnt_limited[j], 1) << h.name;
    EXPECT_EQ(m.jnt_range[2 * j], h.low) << h.name;
    EXPECT_EQ(m.jnt_range[2 * j + 1], h.high) << h.name;
    EXPECT_EQ(m.jnt_stiffness[j], h.stiffness) << h.name;
    const int dof = m.jnt_dofadr[j];
    EXPECT_EQ(m.dof_damping[dof], h.damping) << h.name;
    EXPECT_EQ(m.dof_armature[dof], 0.1) << h.name;
    const int motor = Id(m, mjOBJ_ACTUATOR, h.name);
    EXPECT_EQ(motor, k) << h.name;
    EXPECT_EQ(m.actuator_trnid[2 * motor], j) << h.name;
    EXPECT_EQ(m.actuator_gear[6 * motor], h.gear) << h.name;
    EXPECT_EQ(m.actuator_ctrllimited[motor], 1) << h.name;
    EXPECT_EQ(m.actuator_ctrlrange[2 * motor], -1.0) << h.name;
    EXPECT_EQ(m.actuator_ctrlrange[2 * motor + 1], 1.0) << h.name;
  }
  const std::array<std::pair<const char*, int>, 3> roots{
      {{"rootx", mjJNT_SLIDE}, {"rootz", mjJNT_SLIDE}, {"rooty", mjJNT_HINGE}}};
  for (int k = 0; k < 3; ++k) {
    const int j = Id(m, mjOBJ_JOINT, roots[static_cast<std::size_t>(k)].first);
    EXPECT_EQ(j, k);
    EXPECT_EQ(m.jnt_type[j], roots[static_cast<std::size_t>(k)].second);
    EXPECT_EQ(m.jnt_limited[j], 0);
    EXPECT_EQ(m.jnt_stiffness[j], 0.0);
    EXPECT_EQ(m.dof_damping[j], 0.0);
    EXPECT_EQ(m.dof_armature[j], 0.0);
  }
}

TEST(HalfCheetahModelTest, OnlyTheFloorCollidesWithTheRobot) {
  const std::shared_ptr<const mjModel> model = CompileHalfCheetahModel();
  const mjModel& m = *model;
  const int floor = Id(m, mjOBJ_GEOM, "floor");
  EXPECT_EQ(m.geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m.geom_conaffinity[floor], 1);
  for (int g = 0; g < m.ngeom; ++g) {
    EXPECT_EQ(m.geom_friction[3 * g], 0.4) << g;
    EXPECT_EQ(m.geom_friction[3 * g + 1], 0.1) << g;
    EXPECT_EQ(m.geom_condim[g], 3) << g;
    if (g == floor) continue;
    EXPECT_EQ(m.geom_type[g], mjGEOM_CAPSULE) << g;
    EXPECT_EQ(m.geom_size[3 * g], 0.046) << g;
    EXPECT_EQ(m.geom_contype[g], 1) << g;
    EXPECT_EQ(m.geom_conaffinity[g], 0) << g;
  }
}

}  // namespace
}  // namespace swarm::core::envs
