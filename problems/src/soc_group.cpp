#include "detail/soc_group.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "dpem/dp/simd_clones.hpp"

// The vectors pass only between inlined code; the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace dpem::problems::detail {

namespace {

using Vec = double __attribute__((vector_size(32)));
using Mask = int64_t __attribute__((vector_size(32)));
using Bytes4 = uint8_t __attribute__((vector_size(4)));

inline __attribute__((always_inline)) Vec Splat(double v) { return Vec{v, v, v, v}; }

struct GroupConstants {
  double ocv, ocv_squared, four_r_dis, four_r_chg, half_over_r_dis, half_over_r_chg;
  double peak_dis, peak_chg, max_discharge, min_current, eta, minus_inverse_capacity, h, soc;
};

// One pair, for the lanes that do not fill a vector: the operations of a lane.
inline void ScalarPair(const GroupConstants& g, double p, uint8_t combination_ok, double* next,
                       uint8_t* feasible) {
  const bool discharging = p > 0.0;
  const double discriminant = g.ocv_squared - (discharging ? g.four_r_dis : g.four_r_chg) * p;
  const bool solvable = discriminant >= 0.0;
  const double root = std::sqrt(discriminant > 0.0 ? discriminant : 0.0);
  const double half_over_r = discharging ? g.half_over_r_dis : g.half_over_r_chg;
  const double root_current =
      (discharging ? g.four_r_dis : g.four_r_chg) > 0.0 ? (g.ocv - root) * half_over_r : p / g.ocv;
  const double current = solvable ? root_current : (discharging ? g.peak_dis : g.peak_chg);
  const bool ok = solvable && current <= g.max_discharge && current >= g.min_current;
  const double soc_rate = (current < 0.0 ? g.eta * current : current) * g.minus_inverse_capacity;
  *next = g.soc + g.h * soc_rate;
  *feasible = static_cast<uint8_t>(combination_ok != 0 && ok);
}

// Explicit 4-wide vectors (AVX2 or AVX-512VL, or two SSE2 halves in the baseline clone): the
// automatic vectorizer unrolls this loop 8-fold for the byte stores and spills. Both branches of
// every select are computed, each lane keeping the one the scalar code takes. Both resistances are
// positive (SocGroup sends the others to ScalarPair): a square root per pair and no division.
DPEM_SIMD_CLONES void Group(const GroupConstants& g, const double* __restrict power,
                            const uint8_t* __restrict ok_in, int64_t n, double* __restrict soc_next,
                            uint8_t* __restrict feasible) {
  const Vec zero = Splat(0.0);
  const Vec ocv = Splat(g.ocv), ocv_squared = Splat(g.ocv_squared);
  const Vec four_r_dis = Splat(g.four_r_dis), four_r_chg = Splat(g.four_r_chg);
  const Vec half_over_r_dis = Splat(g.half_over_r_dis), half_over_r_chg = Splat(g.half_over_r_chg);
  const Vec peak_dis = Splat(g.peak_dis), peak_chg = Splat(g.peak_chg);
  const Vec max_discharge = Splat(g.max_discharge), min_current = Splat(g.min_current);
  const Vec eta = Splat(g.eta), minus_inverse_capacity = Splat(g.minus_inverse_capacity);
  const Vec h = Splat(g.h), soc = Splat(g.soc);
  int64_t j = 0;
  for (; j + 4 <= n; j += 4) {
    Vec p;
    std::memcpy(&p, power + j, sizeof p);
    const Mask discharging = p > zero;
    const Vec discriminant = ocv_squared - (discharging ? four_r_dis : four_r_chg) * p;
    const Mask solvable = discriminant >= zero;
    const Vec clamped = discriminant > zero ? discriminant : zero;
    Vec root;
    for (int l = 0; l < 4; ++l) root[l] = __builtin_sqrt(clamped[l]);
    const Vec root_current = (ocv - root) * (discharging ? half_over_r_dis : half_over_r_chg);
    const Vec current = solvable ? root_current : (discharging ? peak_dis : peak_chg);
    const Mask ok = solvable & (current <= max_discharge) & (current >= min_current);
    const Vec soc_rate = (current < zero ? eta * current : current) * minus_inverse_capacity;
    const Vec next = soc + h * soc_rate;
    std::memcpy(soc_next + j, &next, sizeof next);
    // Little endian: lane l's flag is byte l of the word. The lanes narrowed to bytes in the
    // vector (one instruction with AVX-512, a few shuffles with AVX2): the four extractions,
    // shifts and ors of the lanes one by one were half of this loop's time.
    const Bytes4 flags = __builtin_convertvector(ok & 1, Bytes4);
    uint32_t word, lanes;
    std::memcpy(&word, ok_in + j, sizeof word);
    std::memcpy(&lanes, &flags, sizeof lanes);
    word &= lanes;
    std::memcpy(feasible + j, &word, sizeof word);
  }
  for (; j < n; ++j) ScalarPair(g, power[j], ok_in[j], soc_next + j, feasible + j);
}

}  // namespace

void SocGroup(const models::BatteryParameters& b, double h, double soc, double ocv, double r_dis,
              double r_chg, const double* power, const double* fuel, const uint8_t* combination_ok,
              int64_t n, double* soc_next, double* cost, uint8_t* feasible) {
  // What depends on the state and the resistance in use only, once: the same operations on the
  // same operands as per pair.
  GroupConstants g;
  g.ocv = ocv;
  g.ocv_squared = ocv * ocv;
  g.four_r_dis = 4.0 * r_dis;
  g.four_r_chg = 4.0 * r_chg;
  g.half_over_r_dis = 0.5 / r_dis;
  g.half_over_r_chg = 0.5 / r_chg;
  g.peak_dis = ocv / (2.0 * r_dis);
  g.peak_chg = ocv / (2.0 * r_chg);
  g.max_discharge = b.max_discharge_current;
  g.min_current = -b.max_charge_current;
  g.eta = b.coulombic_efficiency;
  g.minus_inverse_capacity = -1.0 / b.capacity;
  g.h = h;
  g.soc = soc;
  if (r_dis > 0.0 && r_chg > 0.0) {
    Group(g, power, combination_ok, n, soc_next, feasible);
  } else {
    for (int64_t j = 0; j < n; ++j)
      ScalarPair(g, power[j], combination_ok[j], soc_next + j, feasible + j);
  }
  std::copy_n(fuel, n, cost);
}

}  // namespace dpem::problems::detail
