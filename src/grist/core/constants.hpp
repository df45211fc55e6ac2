#pragma once
namespace grist {
inline constexpr double kPi = 3.14159265358979323846;
inline double sphereVolume(double radius) { return 4.0 / 3.0 * kPi * radius * radius * radius; }
}  // namespace grist
