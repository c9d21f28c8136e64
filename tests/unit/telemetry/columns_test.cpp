#include "telemetry/columns.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace rig::telemetry {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

double parse(const std::string& s) {
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(res.ec, std::errc()) << s;
  EXPECT_EQ(res.ptr, s.data() + s.size()) << s;
  return v;
}

std::string format(const Columns& cols, const Record& r) {
  std::vector<char> buf(cols.max_row_chars());
  const std::size_t n = cols.format_row(r, buf);
  EXPECT_GT(n, 0u);
  EXPECT_EQ(buf[n - 1], '\n');
  return std::string(buf.data(), n - 1);
}

TEST(Columns, HeaderNamesEveryColumnWithItsUnit) {
  const Columns cols({{"force", ControlledVariable::force, {"p_term_V", "i_term_V"}}});
  EXPECT_EQ(cols.header(),
            "t_s,cycle,latency_us,compute_us,state,fault,"
            "force.reference_N,force.error_N,force.force_N,force.position_m,force.velocity_mps,"
            "force.pressure_a_Pa,force.pressure_b_Pa,force.supply_Pa,force.return_Pa,"
            "force.far_end_position_m,force.far_end_velocity_mps,force.invalid_mask,"
            "force.valve_V,force.drive_speed_radps,force.far_end_cmd_m,"
            "force.p_term_V,force.i_term_V");
  EXPECT_EQ(cols.count(), split(cols.header(), ',').size());
}

TEST(Columns, PositionChannelReferenceAndErrorAreInMetres) {
  const Columns cols({{"ram", ControlledVariable::position, {}}});
  EXPECT_NE(cols.header().find("ram.reference_m,ram.error_m,"), std::string::npos);
  EXPECT_EQ(cols.header().find("_N,ram.error"), std::string::npos);
}

TEST(Columns, EachChannelGetsItsOwnPrefixedBlock) {
  const Columns cols(
      {{"a", ControlledVariable::force, {"x"}}, {"b", ControlledVariable::position, {"y", "z"}}});
  const auto names = split(cols.header(), ',');
  const std::size_t per_channel = 15;  // reference, error, 9 signals, mask, 3 command fields
  EXPECT_EQ(names.size(), 6 + (per_channel + 1) + (per_channel + 2));
  EXPECT_EQ(names[6], "a.reference_N");
  EXPECT_EQ(names[6 + per_channel], "a.x");
  EXPECT_EQ(names[6 + per_channel + 1], "b.reference_m");
  EXPECT_EQ(names.back(), "b.z");
}

TEST(Columns, RowParsesBackToTheRecordValues) {
  const Columns cols({{"force", ControlledVariable::force, {"p_term_V"}}});
  Record r;
  r.t_s = 1.2345;
  r.cycle = 12345678901234ull;
  r.latency_us = 12.5;
  r.compute_us = 87.25;
  r.state = 3;
  r.fault = 7;
  auto& c = r.ch[0];
  c.reference = 5000.0 / 3.0;
  c.error = -1e-7;
  c.y.force_N = 4999.999;
  c.y.position_m = -0.0123;
  c.y.velocity_mps = 0.1;
  c.y.pressure_a_Pa = 2.1e7;
  c.y.pressure_b_Pa = 1e5;
  c.y.supply_Pa = 2.1e7 + 0.5;
  c.y.return_Pa = 3e5;
  c.y.far_end_position_m = 0.02;
  c.y.far_end_velocity_mps = -0.3;
  c.u.valve_V = -9.87654321;
  c.u.drive_speed_radps = 314.159;
  c.u.far_end.value = 0.0199;
  c.internals[0] = 1.0 / 7.0;
  c.internals[1] = 999.0;  // beyond the declared internals: must not appear

  const auto f = split(format(cols, r), ',');
  ASSERT_EQ(f.size(), cols.count());
  const std::vector<double> expect = {r.t_s,
                                      static_cast<double>(r.cycle),
                                      r.latency_us,
                                      r.compute_us,
                                      3.0,
                                      7.0,
                                      c.reference,
                                      c.error,
                                      c.y.force_N,
                                      c.y.position_m,
                                      c.y.velocity_mps,
                                      c.y.pressure_a_Pa,
                                      c.y.pressure_b_Pa,
                                      c.y.supply_Pa,
                                      c.y.return_Pa,
                                      c.y.far_end_position_m,
                                      c.y.far_end_velocity_mps,
                                      0.0,
                                      c.u.valve_V,
                                      c.u.drive_speed_radps,
                                      c.u.far_end.value,
                                      c.internals[0]};
  ASSERT_EQ(expect.size(), f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i == 1) {
      EXPECT_EQ(f[i], "12345678901234");
    } else {
      EXPECT_EQ(parse(f[i]), expect[i]) << cols.names()[i];  // exact: shortest round-trip form
    }
  }
}

TEST(Columns, InvalidMaskSetsOneBitPerInvalidSignal) {
  const Columns cols({{"force", ControlledVariable::force, {}}});
  Record r;
  r.ch[0].y.mark(Signal::position, Fault::stale);    // bit 1
  r.ch[0].y.mark(Signal::supply, Fault::saturated);  // bit 4
  const auto f = split(format(cols, r), ',');
  const auto mask_col = static_cast<std::size_t>(6 + 11);
  ASSERT_EQ(cols.names()[mask_col], "force.invalid_mask");
  EXPECT_EQ(f[mask_col], std::to_string((1 << 1) | (1 << 4)));
}

TEST(Columns, NonFiniteValuesAreWrittenAsNanAndInf) {
  const Columns cols({{"force", ControlledVariable::force, {}}});
  Record r;
  r.ch[0].error = std::nan("");
  r.ch[0].u.valve_V = -INFINITY;
  const auto f = split(format(cols, r), ',');
  EXPECT_EQ(f[7], "nan");
  EXPECT_EQ(f[18], "-inf");
}

TEST(Columns, WorstCaseRowFitsTheAdvertisedBound) {
  std::vector<std::string> internals(control::kMaxInternals, "v");
  std::vector<ChannelLayout> layout;
  for (std::size_t i = 0; i < kMaxChannels; ++i) {
    layout.push_back({"c" + std::to_string(i), ControlledVariable::force, internals});
  }
  const Columns cols(layout);
  Record r;
  r.t_s = -2.2250738585072014e-308;  // longest shortest-form doubles everywhere
  r.cycle = ~0ull;
  r.latency_us = r.compute_us = r.t_s;
  for (auto& c : r.ch) {
    c.reference = c.error = c.y.force_N = c.y.position_m = c.y.velocity_mps = r.t_s;
    c.y.pressure_a_Pa = c.y.pressure_b_Pa = c.y.supply_Pa = c.y.return_Pa = r.t_s;
    c.y.far_end_position_m = c.y.far_end_velocity_mps = r.t_s;
    c.u.valve_V = c.u.drive_speed_radps = c.u.far_end.value = r.t_s;
    c.internals.fill(r.t_s);
  }
  const auto row = format(cols, r);
  EXPECT_LT(row.size() + 1, cols.max_row_chars());
  EXPECT_EQ(split(row, ',').size(), cols.count());
}

TEST(Columns, RefusesABufferShorterThanTheBound) {
  const Columns cols({{"force", ControlledVariable::force, {}}});
  std::vector<char> buf(cols.max_row_chars() - 1);
  EXPECT_EQ(cols.format_row(Record{}, buf), 0u);
}

TEST(Columns, RejectsLayoutsThatDoNotFitARecordOrACsvHeader) {
  EXPECT_THROW(Columns(std::vector<ChannelLayout>(kMaxChannels + 1, {"c", {}, {}})),
               std::invalid_argument);
  EXPECT_THROW(Columns({{"c", ControlledVariable::force,
                         std::vector<std::string>(control::kMaxInternals + 1, "v")}}),
               std::invalid_argument);
  EXPECT_THROW(Columns({{"a,b", ControlledVariable::force, {}}}), std::invalid_argument);
  EXPECT_THROW(Columns({{"", ControlledVariable::force, {}}}), std::invalid_argument);
  EXPECT_THROW(Columns({{"a", ControlledVariable::force, {"x\ny"}}}), std::invalid_argument);
}

}  // namespace
}  // namespace rig::telemetry
