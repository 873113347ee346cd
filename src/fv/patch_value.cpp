#include "vtank/fv/patch_value.hpp"

#include "vtank/core/error.hpp"

#include <algorithm>
#include <string>

namespace vtank::fv {

template <class T>
TimeTable<T>::TimeTable(std::vector<double> times, std::vector<T> values)
    : times_(std::move(times)), values_(std::move(values)) {
  if (times_.empty() || times_.size() != values_.size()) {
    throw InputError("time table: need as many values as times (got " +
                     std::to_string(times_.size()) + " times, " + std::to_string(values_.size()) +
                     " values)");
  }
  for (std::size_t i = 1; i < times_.size(); ++i) {
    if (!(times_[i] > times_[i - 1])) {
      throw InputError("time table: times must ascend strictly (entry " + std::to_string(i) + ")");
    }
  }
}

template <class T> T TimeTable<T>::operator()(double t) const {
  if (t <= times_.front())
    return values_.front();
  if (t >= times_.back())
    return values_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto i = static_cast<std::size_t>(it - times_.begin());
  const double s = (t - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return T(values_[i - 1] * (1.0 - s) + values_[i] * s);
}

template class TimeTable<double>;
template class TimeTable<Vec3>;

} // namespace vtank::fv
