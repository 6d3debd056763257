#pragma once
// Drives one block alone, for unit tests: set its time, inputs and states, then
// ask for its outputs, derivatives, discrete update or initial conditions.
//
//   Gain gain(K);
//   BlockHarness h(gain);
//   h.set_input("u", u);  // or by index: h.set_input(0, u)
//   EXPECT_TRUE(h.output("y").isApprox(K * u));
#include <Eigen/Core>
#include <string>
#include <vector>

#include "framework/engine/block.hpp"

namespace flotilla::testing {

class BlockHarness {
 public:
  explicit BlockHarness(const Block& block);

  void set_time(double t) { shared_.time = t; }
  void set_input(int i, const Eigen::VectorXd& value);
  void set_input(const std::string& name, const Eigen::VectorXd& value);
  void set_state(const Eigen::VectorXd& x);
  void set_discrete_state(const Eigen::VectorXd& xd);

  // Runs outputs() and returns output port i.
  Eigen::VectorXd output(int i);
  Eigen::VectorXd output(const std::string& name);
  Eigen::VectorXd derivatives();
  Eigen::VectorXd update();
  // Runs initial_conditions() and returns {x0, xd0}.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> initial_conditions();

  const Context& context() const { return context_; }

 private:
  // The index of the input or output port `name`; throws std::invalid_argument naming the
  // block's ports when it has none of that name.
  int input_port(const std::string& name) const;
  int output_port(const std::string& name) const;

  const Block& block_;
  SharedValues shared_;
  std::vector<std::vector<double>> input_values_;
  std::vector<std::vector<double>> output_values_;
  std::vector<Slice> inputs_;
  std::vector<Slice> outputs_;
  std::vector<double> x_;
  std::vector<double> xd_;
  Context context_;
};

}  // namespace flotilla::testing
