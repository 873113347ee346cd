#pragma once
// Out-of-line members of config::Field (included by field.hpp).
#include "vtank/core/config/schema_support.hpp"

#include <cmath>

namespace vtank::config {

template <class T> Field<T> &Field<T>::unit(std::string user_unit) {
  to_si_ = unit_to_si(user_unit);
  unit_ = std::move(user_unit);
  return *this;
}

template <class T> std::string Field<T>::range_text() const {
  const std::string unit = unit_.empty() || unit_ == "-" ? "" : " " + unit_;
  if (lo_ && hi_) {
    return "must be in [" + format_number(*lo_) + ", " + format_number(*hi_) + "]" + unit;
  }
  if (lo_) {
    return std::string("must be ") + (lo_open_ ? "> " : ">= ") + format_number(*lo_) + unit;
  }
  if (hi_) {
    return "must be <= " + format_number(*hi_) + unit;
  }
  return {};
}

template <class T> void Field<T>::check_range(const Table &table, double value) const {
  const bool too_low = lo_ && (lo_open_ ? value <= *lo_ : value < *lo_);
  const bool too_high = hi_ && value > *hi_;
  if (too_low || too_high || std::isnan(value)) {
    const std::string unit = unit_.empty() || unit_ == "-" ? "" : " " + unit_;
    table.fail(key_, "value " + format_number(value) + unit + " is out of range, " + range_text());
  }
}

template <class T> void Field<T>::check_choice(const Table &table, const std::string &value) const {
  if (choices_.empty()) {
    return;
  }
  for (const auto &choice : choices_) {
    if (choice == value) {
      return;
    }
  }
  table.fail(key_, "value '" + value + "' is not allowed; allowed values: " + join(choices_) +
                       did_you_mean(value, choices_));
}

} // namespace vtank::config
