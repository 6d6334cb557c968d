#include "core/envs/half_cheetah_model.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

namespace swarm::core::envs {
namespace {

constexpr int kCoordinates = 9;
constexpr int kActuators = 6;
constexpr const char* kModelFileName = "half_cheetah.xml";

// Layout: a planar robot (it moves in the x-z plane and pitches about y) of a torso capsule with
// a head, a back leg (thigh, shin, foot) hung at x = -0.5 and a front leg at x = +0.5. Every leg
// hinge turns about the y axis. Only robot-floor contacts exist: the robot's geoms have
// contype 1 and conaffinity 0, the floor conaffinity 1, so robot parts never touch each other.
// Each geom: capsule of radius 0.046 and the given half-length, centred at `pos` in its body's
// frame, its axis turned about y by the given angle. Joint limits are soft (solreflimit,
// solimplimit); the three root joints are free of springs, damping, armature and limits.
constexpr std::string_view kMjcf = R"MJCF(
<mujoco model="bnl_half_cheetah">
  <compiler angle="radian" inertiafromgeom="true" settotalmass="14"/>
  <option timestep="0.01" gravity="0 0 -9.81"/>
  <size nstack="300000"/>
  <default>
    <joint limited="true" armature="0.1" solreflimit="0.02 1" solimplimit="0 0.8 0.03"/>
    <geom contype="1" conaffinity="0" condim="3" friction="0.4 0.1 0.1"
          solref="0.02 1" solimp="0 0.8 0.01"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="40 40 40" conaffinity="1"/>
    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false" armature="0"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false" armature="0"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false" armature="0"/>
      <geom name="torso" type="capsule" size="0.046" fromto="-0.5 0 0  0.5 0 0"/>
      <geom name="head" type="capsule" size="0.046 0.15" pos="0.6 0 0.1" axisangle="0 1 0 0.87"/>
      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" type="hinge" axis="0 1 0" range="-0.52 1.05"
               stiffness="240" damping="6"/>
        <geom name="bthigh" type="capsule" size="0.046 0.145" pos="0.1 0 -0.13"
              axisangle="0 1 0 -3.8"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" type="hinge" axis="0 1 0" range="-0.785 0.785"
                 stiffness="180" damping="4.5"/>
          <geom name="bshin" type="capsule" size="0.046 0.15" pos="-0.14 0 -0.07"
                axisangle="0 1 0 -2.03"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" type="hinge" axis="0 1 0" range="-0.4 0.785"
                   stiffness="120" damping="3"/>
            <geom name="bfoot" type="capsule" size="0.046 0.094" pos="0.03 0 -0.097"
                  axisangle="0 1 0 -0.27"/>
          </body>
        </body>
      </body>
      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" type="hinge" axis="0 1 0" range="-1 0.7"
               stiffness="180" damping="4.5"/>
        <geom name="fthigh" type="capsule" size="0.046 0.133" pos="-0.07 0 -0.12"
              axisangle="0 1 0 0.52"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" type="hinge" axis="0 1 0" range="-1.2 0.87"
                 stiffness="120" damping="3"/>
          <geom name="fshin" type="capsule" size="0.046 0.106" pos="0.065 0 -0.09"
                axisangle="0 1 0 -0.6"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" type="hinge" axis="0 1 0" range="-0.5 0.5"
                   stiffness="60" damping="1.5"/>
            <geom name="ffoot" type="capsule" size="0.046 0.07" pos="0.045 0 -0.07"
                  axisangle="0 1 0 -0.6"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="bthigh" joint="bthigh" gear="120"/>
    <motor name="bshin" joint="bshin" gear="90"/>
    <motor name="bfoot" joint="bfoot" gear="60"/>
    <motor name="fthigh" joint="fthigh" gear="120"/>
    <motor name="fshin" joint="fshin" gear="60"/>
    <motor name="ffoot" joint="ffoot" gear="30"/>
  </actuator>
</mujoco>
)MJCF";

}  // namespace

std::string_view HalfCheetahMjcf() { return kMjcf; }

// MuJoCo 2.2 has no parse-from-string call: the text goes into an in-memory file system, where
// mj_loadXML looks a name up before trying the disk.
std::shared_ptr<const mjModel> CompileHalfCheetahModel() {
  // mjVFS holds fixed arrays for 2000 file names (about 2 MB): heap, not stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFileName, static_cast<int>(kMjcf.size())) != 0) {
    throw std::runtime_error("HalfCheetah: cannot create the in-memory model file");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kModelFileName)], kMjcf.data(),
              kMjcf.size());
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(kModelFileName, vfs.get(), error.data(), error.size());
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw std::runtime_error(std::string("HalfCheetah: MuJoCo rejected the model: ") +
                             error.data());
  }
  if (model->nq != kCoordinates || model->nv != kCoordinates || model->nu != kActuators) {
    mj_deleteModel(model);
    throw std::runtime_error("HalfCheetah: the compiled model has unexpected sizes");
  }
  return {model, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); }};
}

}  // namespace swarm::core::envs
