#pragma once
/// Small fixed-size linear algebra used throughout vtank (Eigen 3.4). All quantities SI.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace vtank {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Quat = Eigen::Quaterniond;

/// Index of a mesh entity or matrix row on one rank.
using Index = std::int32_t;

} // namespace vtank
