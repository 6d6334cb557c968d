# core/: pure C++20 + Eigen (+ Box2D for the LunarLander env). No DDS, YAML, FCL, file I/O or
# threads. One static library per concept folder; dependencies point downwards only.
set(core ${PROJECT_SOURCE_DIR}/core)
bnl_folder_library(bnl_core_math ${core}/math DEPS Eigen3::Eigen)
bnl_folder_library(bnl_core_learning ${core}/learning DEPS bnl_core_math)
bnl_folder_library(bnl_core_envs ${core}/envs DEPS bnl_core_math)
# LunarLander-v2 (core/envs/lunar_lander.cpp) runs on Debian's Box2D 2.4; private: no Box2D
# header leaves the envs library.
find_package(box2d 2.4 REQUIRED CONFIG)
target_link_libraries(bnl_core_envs PRIVATE box2d::box2d)
# HalfCheetah-v4 (core/envs/half_cheetah.cpp) runs on Debian's MuJoCo 2.2 (libmujoco-dev, which
# ships headers, libmujoco.so and this CMake config, no pkg-config file); private as Box2D.
find_package(mujoco 2.2 REQUIRED CONFIG GLOBAL)  # GLOBAL: tests/core/envs reads the model too
target_link_libraries(bnl_core_envs PRIVATE mujoco::mujoco)
# The classic-control envs replay Gymnasium episodes bit for bit: no fused multiply-adds
# (../shared/specs/envs.md, "Bit-exactness" 3).
target_compile_options(bnl_core_envs PRIVATE -ffp-contract=off)
# GCC 12.2's SLP vectorizer drops the float32 rounding in a pair of stores like
# `s = {double(float(p)), double(float(v))}` (seen in MountainCarContinuous, which stores its
# state as float32; also at -O2). Without SLP vectorization the rounding is kept.
target_compile_options(bnl_core_envs PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>)
bnl_folder_library(bnl_core_control ${core}/control DEPS Eigen3::Eigen bnl_core_math)
bnl_folder_library(bnl_core_config ${core}/config DEPS bnl_core_control)
bnl_folder_library(bnl_core_formation ${core}/formation DEPS bnl_core_config bnl_core_control bnl_core_math
  bnl_core_learning)
