// A driving cycle: the speed the vehicle must follow over time, with optional road grade and gear
// columns, and the per-stage values the quasistatic models use.
//
// Discretization (Guzzella & Sciarretta, ch. 2 and Appendix III): stage k covers [t_k, t_k+1] of
// length h_k = t_k+1 - t_k, with the mean speed v = (v_k + v_k+1)/2 and the constant acceleration
// a = (v_k+1 - v_k)/h_k. The speed is piecewise linear between the samples, so the distance is the
// trapezoidal integral sum h_k v.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dpem/models/arrays.hpp"

namespace dpem::models {

// Below this speed (m/s) the vehicle stands still: no rolling resistance, the stage counts as idle.
inline constexpr double kStandstillSpeed = 1e-3;

// Speed unit factors to m/s.
// The longest cycle dpem accepts (s): 11.6 days, far beyond any driving cycle, yet short enough
// that its stages at any accepted time step can be counted, sized and checked against the memory
// before anything is allocated.
inline constexpr double kMaxCycleDuration = 1e6;
// The most samples a resampled cycle may have (at 1e6 s, a step of 0.1 s).
inline constexpr double kMaxCycleSamples = 1e7;

inline constexpr double kKmhToMps = 1.0 / 3.6;
inline constexpr double kMphToMps = 0.44704;  // 1 mile = 1609.344 m (exact)

using GearArray = Eigen::ArrayXi;

class Cycle {
 public:
  Cycle() = default;
  // time (s) strictly increasing and finite; speed (m/s) finite and >= 0; grade (rad, the road
  // angle alpha, positive uphill) empty or one per sample with |alpha| < pi/2; gear empty or one
  // per sample, >= 0 (0 = neutral). At least two samples. Throws DataError naming the cycle and
  // the sample otherwise.
  Cycle(std::string name, Array time, Array speed, Array grade = Array(),
        GearArray gear = GearArray());

  const std::string& name() const { return name_; }
  void set_name(std::string name) { name_ = std::move(name); }

  // Samples (one per time point).
  int num_samples() const { return static_cast<int>(time_.size()); }
  const Array& time() const { return time_; }
  const Array& speed() const { return speed_; }
  bool has_grade() const { return grade_.size() > 0; }
  bool has_gear() const { return gear_.size() > 0; }
  // Zeros when the cycle has no grade column.
  Array grade() const;
  // Empty when the cycle has no gear column.
  const GearArray& gear() const { return gear_; }

  // Stages (one per interval [t_k, t_k+1]): N = num_samples() - 1 entries each.
  int num_stages() const { return num_samples() - 1; }
  Array StageStep() const;          // h_k (s)
  Array StageSpeed() const;         // (v_k + v_k+1) / 2 (m/s)
  Array StageAcceleration() const;  // (v_k+1 - v_k) / h_k (m/s^2)
  Array StageGrade() const;         // (alpha_k + alpha_k+1) / 2 (rad); zeros without grade
  GearArray StageGear() const;      // gear_k, the gear at the start of the stage; empty without
  // True where the vehicle stands still during the stage (both samples below kStandstillSpeed).
  Mask StageStandstill() const;

  // The step when all stages have the same length (within 1e-9 s), else 0.
  double UniformStep() const;

  // Totals. Distance (m) is sum h_k (v_k + v_k+1)/2; the mean speed is distance / duration, idle
  // time included (the regulation's "average speed"); the idle share is the fraction of the
  // duration spent at standstill.
  double Duration() const;
  double Distance() const;
  double MaxSpeed() const;
  double MeanSpeed() const;
  // Mean speed over the stages in motion only.
  double MeanDrivingSpeed() const;
  double IdleShare() const;

  // The cycle sampled every h seconds from its first time on, by linear interpolation of speed
  // and grade; gears are held (the gear of the last sample at or before each new time). A final
  // partial step shorter than h is dropped. Throws DataError for h <= 0 or h longer than the cycle.
  Cycle Resampled(double h) const;

 private:
  std::string name_;
  Array time_, speed_, grade_;
  GearArray gear_;
};

// The cycles one after the other: each next cycle is shifted so that its first time is the end
// time of the previous one, and its first sample, which must repeat the previous end speed (within
// 1e-9 m/s), is dropped. All must agree on having grade and gear columns. Throws DataError.
Cycle Concatenate(std::string name, const std::vector<Cycle>& parts);

}  // namespace dpem::models
