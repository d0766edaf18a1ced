#include "tests/validation/readers/test_files.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <catch2/catch.hpp>

namespace biofid::readers::testing {

std::string FortranE(double v, int width, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*E", digits, v);
  std::string s = buffer;
  const size_t e = s.find('E');
  if (e != std::string::npos && s.size() - e - 2 == 3) s.erase(e, 1);  // E-100 -> -100
  if (static_cast<int>(s.size()) < width) s.insert(0, static_cast<size_t>(width) - s.size(), ' ');
  return s;
}

std::string LsDynaBanner(const std::vector<std::pair<long long, std::string>>& legend) {
  std::string out =
      " biofid reader test model                                                \n"
      "                    ls-dyna smp d R13 R13.1_000_0000000 date 01/01/2024\n";
  if (!legend.empty()) {
    out += "\n{BEGIN LEGEND}\n Entity #        Title\n";
    for (const auto& [id, title] : legend) out += fmt::format("{:9d}     {:<70}\n", id, title);
    out += "{END LEGEND}\n";
  }
  return out;
}

std::string NodoutBlock(int step, double time, const std::vector<NodeRow>& rows, bool rotational) {
  std::string out = fmt::format(
      "\n\n\n n o d a l   p r i n t   o u t   f o r   t i m e  s t e p{:8d}                    "
      "          ( at time {} )\n\n",
      step,
      FortranE(time, 13, 7).substr(0));
  out += rotational
             ? " nodal point  x-rot      y-rot       z-rot       x-rot vel   y-rot vel   z-rot vel "
               "  x-rot acc   y-rot acc   z-rot acc\n"
             : " nodal point  x-disp     y-disp      z-disp      x-vel       y-vel       z-vel     "
               " x-accl      y-accl      z-accl      x-coor      y-coor      z-coor\n";
  for (const NodeRow& row : rows) {
    out += fmt::format("{:9d} ", row.id);
    for (double v : row.values) out += FortranE(v);
    out += '\n';
  }
  return out;
}

void CheckInvariants(const ChannelTable& table) {
  for (const RawChannel& c : table.channels) {
    INFO(c.label());
    REQUIRE(c.time.size() == c.value.size());
    for (size_t i = 0; i < c.time.size(); ++i) {
      REQUIRE(std::isfinite(c.time[i]));
      REQUIRE(std::isfinite(c.value[i]));
      if (i > 0) REQUIRE(c.time[i] > c.time[i - 1]);
    }
  }
}

}  // namespace biofid::readers::testing
