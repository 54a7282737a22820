// Basic types shared by every module. SI units throughout: m, kg, s, N, Pa, J.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ice {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Every error a user can cause (bad input, bad file, bad option) is an
// ice::Error with a one-line message naming what is wrong; the apps print
// "<tool>: error: <message>" and exit non-zero.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Conventions (see docs/theory.md):
//  - z is up, the still water surface is z = 0;
//  - the ice sheet lies in plan along +x (x from 0 to its length), y across;
//  - the structure stands at the sheet's x = 0 end and the sheet is pushed
//    in -x by its far end (large x).
inline constexpr double pi = 3.14159265358979323846;

}  // namespace ice
