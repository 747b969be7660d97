#pragma once
// Helpers shared by the closed-loop simulation tests.

#include <unistd.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace lipwalk::sim::testing {

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A fresh, empty-named folder for one test process (it is created by the code under test).
inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("lipwalk_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// Columns of a log.csv by name, each as numbers (columns that are not numbers are skipped).
inline std::map<std::string, std::vector<double>> ReadLogColumns(
    const std::filesystem::path& log_path, const std::vector<std::string>& names) {
  std::ifstream log(log_path);
  std::string line;
  std::getline(log, line);
  std::map<int, std::string> wanted;  // column index -> name
  {
    std::stringstream header(line);
    int index = 0;
    for (std::string name; std::getline(header, name, ','); ++index) {
      if (std::find(names.begin(), names.end(), name) != names.end()) wanted[index] = name;
    }
  }
  std::map<std::string, std::vector<double>> columns;
  for (const std::string& name : names) columns[name];
  while (std::getline(log, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int index = 0; std::getline(row, cell, ','); ++index) {
      const auto column = wanted.find(index);
      if (column != wanted.end()) columns[column->second].push_back(std::stod(cell));
    }
  }
  return columns;
}

// The angles unwrapped: successive differences taken in (-pi, pi].
inline std::vector<double> Unwrapped(const std::vector<double>& angles_rad) {
  std::vector<double> out(angles_rad);
  for (std::size_t i = 1; i < out.size(); ++i) {
    out[i] = out[i - 1] + std::remainder(angles_rad[i] - angles_rad[i - 1], 2.0 * EIGEN_PI);
  }
  return out;
}

}  // namespace lipwalk::sim::testing
