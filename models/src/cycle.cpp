#include "dpem/models/cycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dpem/models/data_error.hpp"

namespace dpem::models {

namespace {

std::string Sample(const std::string& name, Eigen::Index i) {
  return "cycle '" + name + "', sample " + std::to_string(i) + ": ";
}

}  // namespace

Cycle::Cycle(std::string name, Array time, Array speed, Array grade, GearArray gear)
    : name_(std::move(name)),
      time_(std::move(time)),
      speed_(std::move(speed)),
      grade_(std::move(grade)),
      gear_(std::move(gear)) {
  const Eigen::Index n = time_.size();
  if (n < 2) {
    throw DataError("cycle '" + name_ + "': at least two samples are needed, got " +
                    std::to_string(n));
  }
  if (std::abs(time_(n - 1) - time_(0)) > kMaxCycleDuration) {
    throw DataError("cycle '" + name_ + "': it lasts " + std::to_string(time_(n - 1) - time_(0)) +
                    " s, more than the " + std::to_string(kMaxCycleDuration) +
                    " s a cycle may last");
  }
  if (speed_.size() != n) {
    throw DataError("cycle '" + name_ + "': " + std::to_string(n) + " times but " +
                    std::to_string(speed_.size()) + " speeds");
  }
  if (grade_.size() != 0 && grade_.size() != n) {
    throw DataError("cycle '" + name_ + "': " + std::to_string(n) + " times but " +
                    std::to_string(grade_.size()) + " grades");
  }
  if (gear_.size() != 0 && gear_.size() != n) {
    throw DataError("cycle '" + name_ + "': " + std::to_string(n) + " times but " +
                    std::to_string(gear_.size()) + " gears");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(time_(i))) throw DataError(Sample(name_, i) + "time is not finite");
    if (i > 0 && !(time_(i) > time_(i - 1))) {
      throw DataError(Sample(name_, i) + "time " + std::to_string(time_(i)) +
                      " s does not increase strictly (previous " + std::to_string(time_(i - 1)) +
                      " s)");
    }
    if (!std::isfinite(speed_(i)) || speed_(i) < 0.0) {
      throw DataError(Sample(name_, i) + "speed must be finite and >= 0, got " +
                      std::to_string(speed_(i)) + " m/s");
    }
    if (grade_.size() != 0 &&
        !(std::isfinite(grade_(i)) && std::abs(grade_(i)) < std::numbers::pi / 2)) {
      throw DataError(Sample(name_, i) + "grade must be a finite angle in (-pi/2, pi/2) rad, got " +
                      std::to_string(grade_(i)));
    }
    if (gear_.size() != 0 && gear_(i) < 0) {
      throw DataError(Sample(name_, i) + "gear must be >= 0 (0 = neutral), got " +
                      std::to_string(gear_(i)));
    }
  }
}

Array Cycle::grade() const { return has_grade() ? grade_ : Array(Array::Zero(time_.size())); }

Array Cycle::StageStep() const {
  const Eigen::Index n = num_stages();
  return time_.tail(n) - time_.head(n);
}

Array Cycle::StageSpeed() const {
  const Eigen::Index n = num_stages();
  return 0.5 * (speed_.head(n) + speed_.tail(n));
}

Array Cycle::StageAcceleration() const {
  const Eigen::Index n = num_stages();
  return (speed_.tail(n) - speed_.head(n)) / StageStep();
}

Array Cycle::StageGrade() const {
  const Eigen::Index n = num_stages();
  if (!has_grade()) return Array::Zero(n);
  return 0.5 * (grade_.head(n) + grade_.tail(n));
}

GearArray Cycle::StageGear() const {
  if (!has_gear()) return GearArray();
  return gear_.head(num_stages());
}

Mask Cycle::StageStandstill() const {
  const Eigen::Index n = num_stages();
  return (speed_.head(n) < kStandstillSpeed) && (speed_.tail(n) < kStandstillSpeed);
}

double Cycle::UniformStep() const {
  const Array h = StageStep();
  const double h0 = h(0);
  return ((h - h0).abs() <= 1e-9).all() ? h0 : 0.0;
}

double Cycle::Duration() const { return time_(time_.size() - 1) - time_(0); }

double Cycle::Distance() const { return (StageStep() * StageSpeed()).sum(); }

double Cycle::MaxSpeed() const { return speed_.maxCoeff(); }

double Cycle::MeanSpeed() const { return Distance() / Duration(); }

double Cycle::MeanDrivingSpeed() const {
  const Array h = StageStep();
  const Mask idle = StageStandstill();
  const double moving_time = idle.select(0.0, h).sum();
  return moving_time > 0.0 ? Distance() / moving_time : 0.0;
}

double Cycle::IdleShare() const {
  const Array h = StageStep();
  return StageStandstill().select(h, 0.0).sum() / Duration();
}

Cycle Cycle::Resampled(double h) const {
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw DataError("cycle '" + name_ + "': the resampling step must be > 0, got " +
                    std::to_string(h));
  }
  const double duration = Duration();
  // The small tolerance keeps the end sample when the duration is a multiple of h up to rounding.
  const double whole_steps = std::floor(duration / h + 1e-9);
  if (!(whole_steps < kMaxCycleSamples)) {  // checked as a double: the cast would overflow
    throw DataError("cycle '" + name_ + "': resampling its " + std::to_string(duration) +
                    " s at a step of " + std::to_string(h) + " s gives more than " +
                    std::to_string(static_cast<int64_t>(kMaxCycleSamples)) + " samples");
  }
  const auto steps = static_cast<Eigen::Index>(whole_steps);
  if (steps < 1) {
    throw DataError("cycle '" + name_ + "': the resampling step " + std::to_string(h) +
                    " s is longer than the cycle (" + std::to_string(duration) + " s)");
  }
  const Eigen::Index n = steps + 1;
  Array t(n), v(n), alpha(has_grade() ? n : 0);
  GearArray gear(has_gear() ? n : 0);
  Eigen::Index j = 0;  // the original interval [t_j, t_j+1] holding the new time
  const Eigen::Index last = time_.size() - 1;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double ti = std::min(time_(0) + static_cast<double>(i) * h, time_(last));
    while (j < last - 1 && time_(j + 1) <= ti) ++j;
    const double s = std::clamp((ti - time_(j)) / (time_(j + 1) - time_(j)), 0.0, 1.0);
    t(i) = ti;
    v(i) = speed_(j) + s * (speed_(j + 1) - speed_(j));
    if (has_grade()) alpha(i) = grade_(j) + s * (grade_(j + 1) - grade_(j));
    if (has_gear()) gear(i) = (s >= 1.0) ? gear_(j + 1) : gear_(j);
  }
  return Cycle(name_, std::move(t), std::move(v), std::move(alpha), std::move(gear));
}

Cycle Concatenate(std::string name, const std::vector<Cycle>& parts) {
  if (parts.empty()) throw DataError("cycle '" + name + "': nothing to concatenate");
  const bool grade = parts.front().has_grade();
  const bool gear = parts.front().has_gear();
  Eigen::Index n = parts.front().num_samples();
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const Cycle& c = parts[p];
    const Cycle& prev = parts[p - 1];
    if (c.has_grade() != grade || c.has_gear() != gear) {
      throw DataError("cycle '" + name + "': part '" + c.name() +
                      "' differs from the first part in having grade or gear columns");
    }
    if (std::abs(c.speed()(0) - prev.speed()(prev.num_samples() - 1)) > 1e-9) {
      throw DataError("cycle '" + name + "': part '" + c.name() + "' starts at " +
                      std::to_string(c.speed()(0)) + " m/s but part '" + prev.name() +
                      "' ends at " + std::to_string(prev.speed()(prev.num_samples() - 1)) + " m/s");
    }
    n += c.num_samples() - 1;
  }
  Array t(n), v(n), alpha(grade ? n : 0);
  GearArray g(gear ? n : 0);
  Eigen::Index at = 0;
  double offset = 0.0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Cycle& c = parts[p];
    const Eigen::Index skip = p == 0 ? 0 : 1;
    const Eigen::Index m = c.num_samples() - skip;
    const double shift = p == 0 ? 0.0 : offset - c.time()(0);
    t.segment(at, m) = c.time().tail(m) + shift;
    v.segment(at, m) = c.speed().tail(m);
    if (grade) alpha.segment(at, m) = c.grade().tail(m);
    if (gear) g.segment(at, m) = c.gear().tail(m);
    at += m;
    offset = t(at - 1);
  }
  return Cycle(std::move(name), std::move(t), std::move(v), std::move(alpha), std::move(g));
}

}  // namespace dpem::models
