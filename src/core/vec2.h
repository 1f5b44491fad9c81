#pragma once
// 2-D vector in metres (world frame). Plain value type used in every hot loop.
#include <cmath>

namespace sf {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;

  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
  constexpr double norm_sq() const { return x * x + y * y; }
  double norm() const { return std::sqrt(norm_sq()); }
  double angle() const { return std::atan2(y, x); }

  static Vec2 from_polar(double length, double angle_rad) {
    return {length * std::cos(angle_rad), length * std::sin(angle_rad)};
  }
};

constexpr Vec2 operator*(double s, Vec2 v) { return v * s; }
constexpr double distance_sq(Vec2 a, Vec2 b) { return (a - b).norm_sq(); }
inline double distance(Vec2 a, Vec2 b) { return (a - b).norm(); }

}  // namespace sf
