#pragma once
// Shared helpers for tests: locate the reference vectors copied into tests/data.
#include <fstream>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace standoff::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(STANDOFF_TEST_DATA_DIR) + "/" + relative;
}

inline nlohmann::json loadJson(const std::string& relative) {
  std::ifstream in(dataPath(relative));
  if (!in) throw std::runtime_error("cannot open test data " + dataPath(relative));
  return nlohmann::json::parse(in);
}

inline Eigen::MatrixXd toMatrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows.at(0).size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j].get<double>();
  return m;
}

inline Eigen::VectorXd toVector(const nlohmann::json& values) {
  Eigen::VectorXd v(values.size());
  for (size_t i = 0; i < values.size(); ++i) v(i) = values[i].get<double>();
  return v;
}

}  // namespace standoff::test
