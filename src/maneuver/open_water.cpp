#include "vtank/maneuver/open_water.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>

namespace vtank::maneuver {

double OpenWaterModel::ct_star(double /*beta*/) const {
  throw RunError("four-quadrant propeller data (astern operation) not available for propeller "
                 "model '" +
                 type() + "': use type = \"table\" with beta_deg/CT_star");
}

PolynomialKt::PolynomialKt(std::vector<double> k) : k_(std::move(k)) {
  if (k_.empty()) {
    throw InputError("propeller K_T polynomial needs at least one coefficient");
  }
}

double PolynomialKt::kt(double J, double /*Rn*/) const {
  double s = 0.0;
  for (auto it = k_.rbegin(); it != k_.rend(); ++it) {
    s = s * J + *it;
  }
  return s;
}

double interpolate(const std::vector<double> &x, const std::vector<double> &y, double xi) {
  const auto it = std::upper_bound(x.begin() + 1, x.end() - 1, xi);
  const auto i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double w = (xi - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

namespace {
void check_table(const std::vector<double> &x, const std::vector<double> &y, const char *what) {
  if (x.size() != y.size() || x.size() < 2) {
    throw InputError(std::string("propeller table ") + what +
                     ": needs two columns of equal length >= 2");
  }
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (!(x[i] > x[i - 1])) {
      throw InputError(std::string("propeller table ") + what +
                       ": abscissa must be strictly increasing");
    }
  }
}
} // namespace

TableKt::TableKt(std::vector<double> J, std::vector<double> KT, std::vector<double> beta,
                 std::vector<double> CT_star)
    : J_(std::move(J)), KT_(std::move(KT)), beta_(std::move(beta)), CT_(std::move(CT_star)) {
  check_table(J_, KT_, "J/KT");
  if (!beta_.empty() || !CT_.empty()) {
    check_table(beta_, CT_, "beta/CT_star");
  }
}

double TableKt::kt(double J, double /*Rn*/) const { return interpolate(J_, KT_, J); }

double TableKt::ct_star(double beta) const {
  if (beta_.empty()) {
    return OpenWaterModel::ct_star(beta);
  }
  return interpolate(beta_, CT_, beta);
}

} // namespace vtank::maneuver
