#include "dataset_fixtures.h"

#include <cstdio>

namespace puppet::test {

namespace {

std::string format(const char* fmt, double a, double b, double c) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string xyz(double x, double y, double z) {
  return format("%.6f %.6f %.6f", x, y, z);
}

}  // namespace

double msr_x(int frame, int line) {
  return 0.01 * (line + 1) + frame;
}

Fixture msr_fixture() {
  std::string s;
  for (int f = 0; f < 2; ++f) {
    for (int k = 0; k < 20; ++k) {
      if (f == 1 && k == 19) {
        s += "0.000000 0.000000 0.000000 0.000000\n";
        continue;
      }
      const char* c = k == 2 ? "0.000000" : (k == 3 ? "0.250000" : "1.000000");
      s += xyz(msr_x(f, k), -0.01 * (k + 1), 2.5 + 0.1 * f) + " " + c + "\n";
    }
  }
  return {"a01_s02_e03_skeleton3D.txt", s};
}

Fixture utkinect_fixture() {
  std::string s;
  const int numbers[] = {10, 12, 12, 15};
  for (int r = 0; r < 4; ++r) {
    s += std::to_string(numbers[r]) + "  ";
    for (int j = 0; j < 20; ++j) {
      double shift = r == 2 ? 5 : 0;
      s += " " + xyz(0.1 * j + shift, 0.001 * numbers[r], 2 + 0.01 * j);
    }
    s += " \n";
  }
  return {"joints_s01_e01.txt", s};
}

std::string utkinect_labels() {
  return "s01_e01\n"
         "walk: 10 12 \n"
         "carry:  NaN NaN\n"
         "throw: 13 20\n"
         "sitDown: 100 200\n"
         "s02_e01\n"
         "walk: 1 5\n"
         "\n";
}

Fixture msrc12_fixture() {
  std::string s;
  const long long times[] = {1000000, 1033000, 1066000};
  for (int r = 0; r < 3; ++r) {
    s += std::to_string(times[r]);
    for (int j = 0; j < 20; ++j) {
      if (r == 0) {
        s += " 0 0 0 0";
        continue;
      }
      s += " " + xyz(0.01 * j, 0.5 + r, 2.0) + (j == 3 ? " 0.000000" : " 1.000000");
    }
    s += "\n";
  }
  return {"P1_1_1_p06.csv", s};
}

Fixture labanotation_fixture() {
  std::string s;
  const long long ticks[] = {5000, 338000};
  for (int r = 0; r < 2; ++r) {
    s += std::to_string(ticks[r]) + ",";
    for (int j = 0; j < 25; ++j) {
      s += format("%.4f,%.4f,%.4f,", 0.02 * j - 0.2, 0.1 * r, 1.5) + std::to_string(j % 3) + ",";
    }
    s += "\n";
  }
  return {"Ges01_wavehand.csv", s};
}

namespace {

std::string ntu_body(int id, int frame) {
  std::string s = std::to_string(id) + " 0 1 1 1 1 0 0.02764709 0.05745083 2\n25\n";
  for (int j = 0; j < 25; ++j) {
    int state = id == 9 && j == 0 ? 1 : 2;
    s += xyz(0.01 * j + frame, id / 10.0, 3.0) +
         " 277.419 191.8218 1036.233 519.1677 -0.2059419 0.05349901 0.9692109 -0.1239193 " +
         std::to_string(state) + "\n";
  }
  return s;
}

}  // namespace

Fixture ntu_fixture() {
  std::string s = "3\n";
  s += "1\n" + ntu_body(7, 0);
  s += "2\n" + ntu_body(9, 1) + ntu_body(7, 1);
  s += "0\n";
  return {"S001C002P003R004A005.skeleton", s};
}

}  // namespace puppet::test
