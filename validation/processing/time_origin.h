// Time origin: t = 0 where a channel first reaches a threshold in magnitude (contact onset by a
// force threshold), found the same way in a model's response and in every experimental record,
// so that a record that starts before the impactor reaches the specimen and a simulation that
// starts at contact are compared on one time axis.
//
//   std::optional<double> t0 = OnsetTime(force.time, force.value, 500.0);   // first |F| >= 500 N
//   if (t0) ShiftTime(-*t0, &force.time);
//
// The onset is interpolated linearly between the last sample below and the first at or above
// the threshold (the first sample when it already is). Preconditions: increasing time, finite
// values, threshold > 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace biofid::validation {

std::optional<double> OnsetTime(const std::vector<double>& time,
                                const std::vector<double>& value,
                                double threshold);

// time[i] += by.
void ShiftTime(double by, std::vector<double>* time);

// "first time |impactor_force| >= 0.5 kN", for logs and reports.
std::string DescribeOrigin(const std::string& channel, const std::string& threshold);

}  // namespace biofid::validation
