// A 3-vector of plain doubles for the contact law's inner loops.
//
// Why not Vec3: Eigen computes parts of a 3-vector with its own SSE packets,
// and those stop GCC's loop vectorizer, so a loop over many contacts would
// run one contact at a time. Plain3 is scalar code the compiler can put
// into SIMD lanes. Every operation is the one Eigen does for Vec3 (the same
// order of sums), so both give the same numbers, bit for bit.
#pragma once

#include "Types.H"

#include <cmath>

namespace dem
{

struct Plain3
{
    double x, y, z;

    Plain3() = default;
    Plain3(double a, double b, double c) : x(a), y(b), z(c) {}
    explicit Plain3(const Vec3& v) : x(v.x()), y(v.y()), z(v.z()) {}

    Vec3 vec() const { return Vec3(x, y, z); }

    static Plain3 zero() { return Plain3(0, 0, 0); }
};

inline Plain3 operator+(const Plain3& a, const Plain3& b)
{
    return Plain3(a.x + b.x, a.y + b.y, a.z + b.z);
}
inline Plain3 operator-(const Plain3& a, const Plain3& b)
{
    return Plain3(a.x - b.x, a.y - b.y, a.z - b.z);
}
inline Plain3 operator-(const Plain3& a)
{
    return Plain3(-a.x, -a.y, -a.z);
}
inline Plain3 operator*(double s, const Plain3& a)
{
    return Plain3(s*a.x, s*a.y, s*a.z);
}
inline Plain3 operator*(const Plain3& a, double s)
{
    return Plain3(a.x*s, a.y*s, a.z*s);
}
inline Plain3 operator/(const Plain3& a, double s)
{
    return Plain3(a.x/s, a.y/s, a.z/s);
}
inline double dot(const Plain3& a, const Plain3& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}
inline double squaredNorm(const Plain3& a)
{
    return dot(a, a);
}
inline double norm(const Plain3& a)
{
    return std::sqrt(squaredNorm(a));
}
inline Plain3 cross(const Plain3& a, const Plain3& b)
{
    return Plain3
    (
        a.y*b.z - a.z*b.y,
        a.z*b.x - a.x*b.z,
        a.x*b.y - a.y*b.x
    );
}

// A choice between two values without a branch.
inline double select(bool condition, double a, double b)
{
    return condition ? a : b;
}
inline Plain3 select(bool condition, const Plain3& a, const Plain3& b)
{
    return Plain3
    (
        condition ? a.x : b.x,
        condition ? a.y : b.y,
        condition ? a.z : b.z
    );
}

} // namespace dem
