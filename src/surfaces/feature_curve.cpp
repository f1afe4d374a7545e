#include "viscon/surfaces/feature_curve.h"

namespace viscon {

double FeatureCurve::tauMin() const {
  return std::visit([](const auto& c) { return c.tauMin(); }, curve_);
}

double FeatureCurve::tauMax() const {
  return std::visit([](const auto& c) { return c.tauMax(); }, curve_);
}

Vec3 FeatureCurve::point(double tau) const {
  return std::visit([tau](const auto& c) { return c.point(tau); }, curve_);
}

Vec3 FeatureCurve::derivative(double tau) const {
  return std::visit([tau](const auto& c) { return c.derivative(tau); }, curve_);
}

std::string FeatureCurve::describe() const {
  return std::visit([](const auto& c) { return c.describe(); }, curve_);
}

}  // namespace viscon
