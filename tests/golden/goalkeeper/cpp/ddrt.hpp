// The arithmetic of docs/arithmetic.md, where C++ operators alone would differ or be undefined.
// The Python target implements exactly the same selections and wrap-arounds.
// Compile with -ffp-contract=off (no fused multiply-add) and -fno-builtin (every libm function is
// called at run time, never folded by the compiler with its own, differently rounded, MPFR).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace ddrt {

constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int32_t INT_MIN_ = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t INT_MAX_ = std::numeric_limits<std::int32_t>::max();

static_assert(std::numeric_limits<double>::is_iec559, "float is an IEEE 754 double");

// 32-bit two's complement: + - * wrap around (computed unsigned, where wrapping is defined).
inline std::int32_t iadd(std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) + static_cast<std::uint32_t>(b));
}
inline std::int32_t isub(std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) - static_cast<std::uint32_t>(b));
}
inline std::int32_t imul(std::int32_t a, std::int32_t b) {
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}
inline std::int32_t ineg(std::int32_t a) { return static_cast<std::int32_t>(0u - static_cast<std::uint32_t>(a)); }
// Division truncates toward zero, x / 0 == 0, INT_MIN / -1 == INT_MIN; % has the dividend's sign.
inline std::int32_t idiv(std::int32_t a, std::int32_t b) {
    if (b == 0) return 0;
    if (b == -1) return ineg(a);
    return a / b;
}
inline std::int32_t imod(std::int32_t a, std::int32_t b) {
    if (b == 0 || b == -1) return 0;
    return a % b;
}
inline std::int32_t iabs(std::int32_t a) { return a < 0 ? ineg(a) : a; }

// float -> int: toward zero, NaN -> 0, saturating.
inline std::int32_t toint(double x) {
    if (x != x) return 0;
    if (x >= 2147483647.0) return INT_MAX_;
    if (x <= -2147483648.0) return INT_MIN_;
    return static_cast<std::int32_t>(x);
}

// Exactly these selections, in both targets (they decide what happens with NaN and -0.0).
template <class T> inline T min(T a, T b) { return b < a ? b : a; }
template <class T> inline T max(T a, T b) { return a < b ? b : a; }
template <class T> inline T clamp(T x, T lo, T hi) { return min(max(x, lo), hi); }

inline double sinc(double x) { return x == 0.0 ? 1.0 : std::sin(x) / x; }
inline double sign(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

// An array read outside its bounds gives zero (false).
template <class T, std::size_t N> inline const T& at(const std::array<T, N>& a, std::int32_t i) {
    static const T zero{};
    return (i >= 0 && static_cast<std::size_t>(i) < N) ? a[static_cast<std::size_t>(i)] : zero;
}

// The mates' vectors: the first n values are present, left to right.
template <class T, std::size_t N> inline T mates_at(const std::array<T, N>& a, std::int32_t n, std::int32_t i) {
    return (i >= 0 && i < n) ? a[static_cast<std::size_t>(i)] : T{};
}
template <std::size_t N> inline double mates_min(const std::array<double, N>& a, std::int32_t n) {
    double r = INF;
    for (std::int32_t i = 0; i < n; ++i) r = min(r, a[static_cast<std::size_t>(i)]);
    return r;
}
template <std::size_t N> inline double mates_max(const std::array<double, N>& a, std::int32_t n) {
    double r = -INF;
    for (std::int32_t i = 0; i < n; ++i) r = max(r, a[static_cast<std::size_t>(i)]);
    return r;
}
template <std::size_t N> inline double mates_sum(const std::array<double, N>& a, std::int32_t n) {
    double r = 0.0;
    for (std::int32_t i = 0; i < n; ++i) r = r + a[static_cast<std::size_t>(i)];
    return r;
}
template <std::size_t N> inline std::int32_t mates_min(const std::array<std::int32_t, N>& a, std::int32_t n) {
    std::int32_t r = INT_MAX_;
    for (std::int32_t i = 0; i < n; ++i) r = min(r, a[static_cast<std::size_t>(i)]);
    return r;
}
template <std::size_t N> inline std::int32_t mates_max(const std::array<std::int32_t, N>& a, std::int32_t n) {
    std::int32_t r = INT_MIN_;
    for (std::int32_t i = 0; i < n; ++i) r = max(r, a[static_cast<std::size_t>(i)]);
    return r;
}
template <std::size_t N> inline std::int32_t mates_sum(const std::array<std::int32_t, N>& a, std::int32_t n) {
    std::int32_t r = 0;
    for (std::int32_t i = 0; i < n; ++i) r = iadd(r, a[static_cast<std::size_t>(i)]);
    return r;
}
template <std::size_t N> inline bool mates_any(const std::array<bool, N>& a, std::int32_t n) {
    for (std::int32_t i = 0; i < n; ++i) if (a[static_cast<std::size_t>(i)]) return true;
    return false;
}
template <std::size_t N> inline bool mates_all(const std::array<bool, N>& a, std::int32_t n) {
    for (std::int32_t i = 0; i < n; ++i) if (!a[static_cast<std::size_t>(i)]) return false;
    return true;
}

// Values from outside (the C ABI and the main loop carry doubles): conversion to each type.
inline void from_double(double v, double* out) { *out = v; }
inline void from_double(double v, std::int32_t* out) { *out = toint(v); }
inline void from_double(double v, bool* out) { *out = v != 0.0; }
inline double to_double(double v) { return v; }
inline double to_double(std::int32_t v) { return static_cast<double>(v); }
inline double to_double(bool v) { return v ? 1.0 : 0.0; }

// Flattening (row-major) of scalars and nested arrays into doubles, and back.
template <class T> inline void put(const T& v, double*& out) { *out++ = to_double(v); }
template <class T, std::size_t N> inline void put(const std::array<T, N>& a, double*& out) {
    for (const T& v : a) put(v, out);
}
template <class T> inline void take(T& v, const double*& in) { from_double(*in++, &v); }
template <class T, std::size_t N> inline void take(std::array<T, N>& a, const double*& in) {
    for (T& v : a) take(v, in);
}

// x = x + h * dx, elementwise (explicit Euler).
inline void euler(double& x, double h, const double& dx) { x = x + h * dx; }
template <class T, std::size_t N> inline void euler(std::array<T, N>& x, double h, const std::array<T, N>& dx) {
    for (std::size_t i = 0; i < N; ++i) euler(x[i], h, dx[i]);
}

}  // namespace ddrt
