#pragma once
/// The HalfCheetah robot as MJCF text for MuJoCo 2.2 (../shared/specs/envs.md, "HalfCheetah-v4").
/// Written for this project from the published numbers of Gymnasium's half_cheetah.xml: the
/// bodies, capsule geoms, joints (ranges, stiffness, damping, armature), motors (gears, control
/// range), contact parameters, timestep 0.01 s and gravity (0, 0, -9.81) m/s^2, total mass 14 kg
/// with inertia from the geoms. Rendering-only parts (textures, materials, light, camera) are
/// left out: they do not change the physics.
///
/// Units: metres, radians, kilograms, seconds. Generalised coordinates in qpos order: rootx
/// (slide along x), rootz (slide along z), rooty (hinge about y), then the hinges bthigh, bshin,
/// bfoot, fthigh, fshin, ffoot; nq = nv = 9. Actuators in that hinge order, nu = 6.

#include <memory>
#include <string_view>

struct mjModel_;  // MuJoCo's mjModel (<mujoco/mujoco.h>), kept out of this header

namespace swarm::core::envs {

/// The MJCF document (valid for the whole program; no file is read).
std::string_view HalfCheetahMjcf();

/// HalfCheetahMjcf() compiled by MuJoCo (from memory). The model never changes afterwards, so
/// one can be shared by any number of simulations. Throws std::runtime_error with MuJoCo's
/// message if it does not compile, or if it has other than 9 coordinates and 6 actuators.
std::shared_ptr<const mjModel_> CompileHalfCheetahModel();

}  // namespace swarm::core::envs
