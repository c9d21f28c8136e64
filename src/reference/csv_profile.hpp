#pragma once
// Playback of a recorded or designed profile from a CSV file, interpolated by a natural cubic
// spline (see cubic_spline.hpp for the maths and the hold outside the data). Loaded and checked at
// construction (non-RT); at() is a binary search and a cubic.
//
// CSV format: an optional run of '#' comment lines, a header row naming the columns, then one
// row per knot, comma separated; blank lines and '#' lines are skipped anywhere. Times strictly
// increasing, at least 2 rows.
//
// loop: true plays the profile over and over with period t_n - t_0 (period_s() reports it). The
// last value must equal the first so the value is continuous at the join; d1..d3 are not (a
// natural spline has no periodic end conditions): start and end the profile flat if that matters.

#include <memory>
#include <string>
#include <vector>

#include "reference/cubic_spline.hpp"
#include "rig/config.hpp"
#include "rig/trajectory.hpp"

namespace rig::reference {

struct CsvColumns {
  std::vector<double> t_s;
  std::vector<double> values;
};

// Reads two named columns; on failure returns an empty result and sets `error` (with the CSV
// file's line number).
CsvColumns read_csv_columns(const std::string& path, const std::string& time_column,
                            const std::string& value_column, std::string& error);

class CsvProfile final : public Trajectory {
 public:
  CsvProfile(CsvColumns data, bool loop, double start_s);
  [[nodiscard]] Derivatives at(double t_s) const noexcept override;
  [[nodiscard]] double period_s() const noexcept override { return loop_ ? period_ : 0.0; }

 private:
  CubicSpline spline_;
  bool loop_;
  double start_s_;
  double period_;
};

// Keys: file (relative to the YAML file), value_column, time_column = "t_s", loop = false,
// start_s = 0 (shifts the profile's own times).
std::unique_ptr<Trajectory> make_csv(config::Reader& r);

}  // namespace rig::reference
