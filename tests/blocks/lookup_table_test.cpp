// LookupTable1D and LookupTable2D: exact at breakpoints and midpoints, extrapolation both
// ways, the natural cubic spline against its tridiagonal system solved here with Eigen (and a
// case by hand), the parameter errors, and a diagram of both run by the Simulator with CVODE.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "framework/testing/block_harness.hpp"
#include "tests/blocks/block_test_util.hpp"
#include "tests/blocks/diagram_run_util.hpp"

namespace flotilla::lookup_table_test {
namespace {

using testing::BlockHarness;
using testing::make_block;
using testing::vec;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

const Json kX = {-1.0, 0.0, 0.5, 2.0, 4.0};
const Json kT = {3.0, 1.0, -0.5, 0.25, 8.0};

// y of a one-element block at u.
double at(const std::unique_ptr<Block>& block, double u) {
  BlockHarness h(*block);
  h.set_input(0, vec({u}));
  return h.output(0)[0];
}

double at2(const std::unique_ptr<Block>& block, double u1, double u2) {
  BlockHarness h(*block);
  h.set_input(0, vec({u1}));
  h.set_input(1, vec({u2}));
  return h.output(0)[0];
}

Json table_1d(const std::string& interpolation, const std::string& extrapolation = "") {
  Json p = {{"breakpoints", kX}, {"table", kT}, {"interpolation", interpolation}};
  if (!extrapolation.empty()) p["extrapolation"] = extrapolation;
  return p;
}

TEST(LookupTable1D, LinearIsExactAtBreakpointsAndMidpoints) {
  auto block = make_block("LookupTable1D", table_1d("linear"));
  EXPECT_TRUE(testing::has_feedthrough(block->output_ports()[0]));
  for (std::size_t i = 0; i < kX.size(); ++i)
    EXPECT_EQ(at(block, kX[i].get<double>()), kT[i].get<double>()) << i;
  for (std::size_t i = 0; i + 1 < kX.size(); ++i) {
    const double mid = (kX[i].get<double>() + kX[i + 1].get<double>()) / 2;
    EXPECT_EQ(at(block, mid), (kT[i].get<double>() + kT[i + 1].get<double>()) / 2) << i;
  }
  // A quarter into [0.5, 2]: -0.5 + 0.25 (0.25 + 0.5).
  EXPECT_NEAR(at(block, 0.875), -0.3125, 1e-15);
  EXPECT_TRUE(std::isnan(at(block, kNan)));
}

TEST(LookupTable1D, ExtrapolationBothWays) {
  auto linear = make_block("LookupTable1D", table_1d("linear"));  // default: linear
  // Below: the line through (-1, 3) and (0, 1); above: through (2, 0.25) and (4, 8).
  EXPECT_NEAR(at(linear, -3.0), 7.0, 1e-14);
  EXPECT_NEAR(at(linear, 5.0), 8.0 + 3.875, 1e-14);
  auto clip = make_block("LookupTable1D", table_1d("linear", "clip"));
  EXPECT_EQ(at(clip, -3.0), 3.0);
  EXPECT_EQ(at(clip, 1e300), 8.0);
  EXPECT_NEAR(at(clip, 1.0), at(linear, 1.0), 0.0);  // the same inside
}

// Nearest: the nearest breakpoint's value, the upper one halfway; clip outside (its default).
TEST(LookupTable1D, Nearest) {
  auto block = make_block("LookupTable1D", table_1d("nearest"));
  for (std::size_t i = 0; i < kX.size(); ++i)
    EXPECT_EQ(at(block, kX[i].get<double>()), kT[i].get<double>()) << i;
  EXPECT_EQ(at(block, 0.2), 1.0);
  EXPECT_EQ(at(block, 0.3), -0.5);
  EXPECT_EQ(at(block, 0.25), -0.5);  // halfway: the upper
  EXPECT_EQ(at(block, -0.5), 1.0);
  EXPECT_EQ(at(block, 2.9999), 0.25);
  EXPECT_EQ(at(block, 3.0), 8.0);
  EXPECT_EQ(at(block, -10.0), 3.0);
  EXPECT_EQ(at(block, 10.0), 8.0);
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable1D", table_1d("nearest", "linear")),
                       "/params/extrapolation: \"nearest\" interpolation extrapolates by "
                       "\"clip\" only");
}

// The natural spline's second derivatives from the full system (rows M[0] = 0, M[n-1] = 0 and
// the interior equations), solved by Eigen's LU: an independent check of the Thomas sweep.
struct Spline {
  std::vector<double> x, t, m;
  double operator()(double u) const {
    std::size_t i = 0;
    while (i + 2 < x.size() && u >= x[i + 1]) ++i;
    const double h = x[i + 1] - x[i], a = (x[i + 1] - u) / h, b = (u - x[i]) / h;
    return a * t[i] + b * t[i + 1] +
           ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6;
  }
  double end_slope() const {
    const std::size_t n = x.size();
    const double h = x[n - 1] - x[n - 2];
    return (t[n - 1] - t[n - 2]) / h + h * (m[n - 2] + 2 * m[n - 1]) / 6;
  }
  double start_slope() const {
    const double h = x[1] - x[0];
    return (t[1] - t[0]) / h - h * (2 * m[0] + m[1]) / 6;
  }
};

Spline reference_spline(const Json& xs, const Json& ts) {
  Spline s;
  for (const auto& v : xs) s.x.push_back(v.get<double>());
  for (const auto& v : ts) s.t.push_back(v.get<double>());
  const int n = static_cast<int>(s.x.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  A(0, 0) = A(n - 1, n - 1) = 1.0;
  for (int i = 1; i + 1 < n; ++i) {
    const double h0 = s.x[i] - s.x[i - 1], h1 = s.x[i + 1] - s.x[i];
    A(i, i - 1) = h0;
    A(i, i) = 2 * (h0 + h1);
    A(i, i + 1) = h1;
    r[i] = 6 * ((s.t[i + 1] - s.t[i]) / h1 - (s.t[i] - s.t[i - 1]) / h0);
  }
  const Eigen::VectorXd m = A.partialPivLu().solve(r);
  s.m.assign(m.data(), m.data() + n);
  return s;
}

TEST(LookupTable1D, NaturalSplineAgainstItsTridiagonalSystem) {
  auto block = make_block("LookupTable1D", table_1d("cubic_spline"));
  const Spline ref = reference_spline(kX, kT);
  for (std::size_t i = 0; i < kX.size(); ++i)
    EXPECT_EQ(at(block, kX[i].get<double>()), kT[i].get<double>()) << i;
  for (double u = -1.0; u <= 4.0; u += 0.01) EXPECT_NEAR(at(block, u), ref(u), 1e-12) << u;
  // Linear extrapolation continues the end tangents.
  EXPECT_NEAR(at(block, 6.0), 8.0 + 2.0 * ref.end_slope(), 1e-12);
  EXPECT_NEAR(at(block, -2.0), 3.0 - ref.start_slope(), 1e-12);
  // C^1 at the interior breakpoints, S'' = 0 at the ends (central differences).
  const double d = 1e-5;
  for (std::size_t i = 1; i + 1 < kX.size(); ++i) {
    const double x = kX[i].get<double>();
    EXPECT_NEAR((at(block, x + d) - at(block, x)) / d, (at(block, x) - at(block, x - d)) / d, 1e-3);
  }
  for (double x : {-1.0, 4.0}) {
    const double second = (at(block, x + d) - 2 * at(block, x) + at(block, x - d)) / (d * d);
    EXPECT_NEAR(second, 0.0, 1e-3) << x;
  }
  auto clip = make_block("LookupTable1D", table_1d("cubic_spline", "clip"));
  EXPECT_EQ(at(clip, 6.0), 8.0);
  EXPECT_EQ(at(clip, -6.0), 3.0);
}

// By hand: through (0, 0), (1, 1), (2, 0), 2 (1 + 1) M1 = 6 (-1 - 1): M1 = -3, and
// S(0.5) = 0.5 + (0.125 - 0.5)(-3) / 6 = 0.6875; a line is its own natural spline.
TEST(LookupTable1D, NaturalSplineClosedForms) {
  auto hat = make_block("LookupTable1D", {{"breakpoints", {0.0, 1.0, 2.0}},
                                          {"table", {0.0, 1.0, 0.0}},
                                          {"interpolation", "cubic_spline"}});
  EXPECT_NEAR(at(hat, 0.5), 0.6875, 1e-15);
  EXPECT_NEAR(at(hat, 1.5), 0.6875, 1e-15);
  EXPECT_NEAR(at(hat, 1.0), 1.0, 0.0);
  auto line = make_block("LookupTable1D", {{"breakpoints", {0.0, 0.3, 1.0, 2.5}},
                                           {"table", {1.0, 1.6, 3.0, 6.0}},
                                           {"interpolation", "cubic_spline"}});
  for (double u : {-1.0, 0.1, 0.7, 2.0, 3.0}) EXPECT_NEAR(at(line, u), 1.0 + 2.0 * u, 1e-13) << u;
  // Two points: the spline is the line through them.
  auto two = make_block(
      "LookupTable1D",
      {{"breakpoints", {0.0, 2.0}}, {"table", {1.0, 5.0}}, {"interpolation", "cubic_spline"}});
  EXPECT_NEAR(at(two, 0.5), 2.0, 1e-15);
}

TEST(LookupTable1D, ElementWise) {
  Json p = table_1d("linear");
  p["width"] = 3;
  auto block = make_block("LookupTable1D", p);
  EXPECT_EQ(block->input_ports()[0].width, 3);
  EXPECT_EQ(block->output_ports()[0].width, 3);
  BlockHarness h(*block);
  h.set_input(0, vec({0.0, 2.0, 3.0}));
  EXPECT_EQ(h.output(0), vec({1.0, 0.25, 4.125}));
}

TEST(LookupTable1D, Errors) {
  auto make = [](const Json& bp, const Json& table) {
    return make_block("LookupTable1D", {{"breakpoints", bp}, {"table", table}});
  };
  EXPECT_DIAGRAM_ERROR(make({1.0}, {1.0}),
                       "/params/breakpoints: expected at least 2 breakpoints, got 1");
  EXPECT_DIAGRAM_ERROR(make(3.0, 1.0), "expected at least 2 breakpoints, got 1");
  EXPECT_DIAGRAM_ERROR(make(Json::array(), Json::array()),
                       "/params/breakpoints: expected a non-empty array of numbers");
  EXPECT_DIAGRAM_ERROR(make({0.0, 1.0, 1.0}, {1.0, 2.0, 3.0}),
                       "/params/breakpoints/2: breakpoints must be strictly increasing, got 1 "
                       "after 1");
  EXPECT_DIAGRAM_ERROR(make({0.0, 2.0, 1.0}, {1.0, 2.0, 3.0}),
                       "/params/breakpoints/2: breakpoints must be strictly increasing");
  EXPECT_DIAGRAM_ERROR(make({-1e308, 1e308}, {1.0, 2.0}),
                       "/params/breakpoints/1: the spacing from -1e+308 to 1e+308 overflows");
  EXPECT_DIAGRAM_ERROR(make({0.0, 1.0, 2.0}, {1.0, 2.0}),
                       "/params/table: expected 3 values, one per breakpoint, got 2");
  EXPECT_DIAGRAM_ERROR(make({0.0, 1.0}, {1.0, 2.0, 3.0}),
                       "expected 2 values, one per breakpoint, got 3");
  EXPECT_DIAGRAM_ERROR(make({0.0, "x"}, {1.0, 2.0}), "/params/breakpoints/1: expected a number");
  EXPECT_DIAGRAM_ERROR(make({0.0, 1.0}, {1.0, nullptr}), "/params/table/1: expected a number");
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable1D", {{"table", {1.0, 2.0}}}),
                       "missing parameter 'breakpoints'");
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable1D", {{"breakpoints", {1.0, 2.0}}}),
                       "missing parameter 'table'");
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable1D", table_1d("cubic")),
                       "/params/interpolation: expected \"linear\", \"nearest\" or "
                       "\"cubic_spline\", got \"cubic\"");
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable1D", table_1d("linear", "hold")),
                       "/params/extrapolation: expected \"clip\" or \"linear\", got \"hold\"");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("LookupTable1D", table_1d("linear"));
}

// --- 2-D -----------------------------------------------------------------------------------

// f(u1, u2) = 1 + 2 u1 - u2 + 0.5 u1 u2 tabulated on an uneven grid: bilinear interpolation
// reproduces a bilinear function exactly, in every cell and (linear extrapolation) outside.
double bilinear(double u1, double u2) {
  return 1 + 2 * u1 - u2 + 0.5 * u1 * u2;
}

Json table_2d(const std::string& interpolation, const std::string& extrapolation = "") {
  const std::vector<double> x = {0.0, 1.0, 3.0}, z = {-2.0, 0.0, 0.5, 4.0};
  Json rows = Json::array();
  for (double a : x) {
    Json row = Json::array();
    for (double b : z) row.push_back(bilinear(a, b));
    rows.push_back(row);
  }
  Json p = {{"breakpoints_1", x},
            {"breakpoints_2", z},
            {"table", rows},
            {"interpolation", interpolation}};
  if (!extrapolation.empty()) p["extrapolation"] = extrapolation;
  return p;
}

TEST(LookupTable2D, BilinearExactAtNodesMidpointsAndOutside) {
  auto block = make_block("LookupTable2D", table_2d("linear"));
  ASSERT_EQ(block->input_ports().size(), 2u);
  EXPECT_EQ(block->input_ports()[0].name, "u1");
  EXPECT_EQ(block->input_ports()[1].name, "u2");
  for (double a : {0.0, 1.0, 3.0})
    for (double b : {-2.0, 0.0, 0.5, 4.0})
      EXPECT_EQ(at2(block, a, b), bilinear(a, b)) << a << " " << b;
  // The centre of cell [1, 3] x [0, 0.5] is the mean of its corners.
  const double mean = (bilinear(1, 0) + bilinear(3, 0) + bilinear(1, 0.5) + bilinear(3, 0.5)) / 4;
  EXPECT_NEAR(at2(block, 2.0, 0.25), mean, 1e-14);
  for (double a : {-1.5, 0.3, 2.2, 5.0})
    for (double b : {-3.0, -1.0, 0.2, 3.0, 7.0})
      EXPECT_NEAR(at2(block, a, b), bilinear(a, b), 1e-12) << a << " " << b;
  EXPECT_TRUE(std::isnan(at2(block, kNan, 0.0)));
  EXPECT_TRUE(std::isnan(at2(block, 0.0, kNan)));
}

TEST(LookupTable2D, ClipAndNearest) {
  auto clip = make_block("LookupTable2D", table_2d("linear", "clip"));
  EXPECT_NEAR(at2(clip, -5.0, 10.0), bilinear(0.0, 4.0), 1e-14);
  EXPECT_NEAR(at2(clip, 10.0, 0.25), bilinear(3.0, 0.25), 1e-14);
  auto nearest = make_block("LookupTable2D", table_2d("nearest"));
  EXPECT_EQ(at2(nearest, 0.4, 0.3), bilinear(0.0, 0.5));
  EXPECT_EQ(at2(nearest, 2.0, -1.0), bilinear(3.0, 0.0));  // both halfway: the upper ones
  EXPECT_EQ(at2(nearest, -9.0, 9.0), bilinear(0.0, 4.0));
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", table_2d("nearest", "linear")),
                       "\"nearest\" interpolation extrapolates by \"clip\" only");
}

TEST(LookupTable2D, ElementWiseAndErrors) {
  Json p = table_2d("linear");
  p["width"] = 2;
  auto block = make_block("LookupTable2D", p);
  BlockHarness h(*block);
  h.set_input(0, vec({0.0, 3.0}));
  h.set_input(1, vec({4.0, -2.0}));
  EXPECT_EQ(h.output(0), vec({bilinear(0, 4), bilinear(3, -2)}));

  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", table_2d("cubic_spline")),
                       "/params/interpolation: expected \"linear\" or \"nearest\", got "
                       "\"cubic_spline\"");
  Json wrong_rows = table_2d("linear");
  wrong_rows["breakpoints_1"] = {0.0, 1.0};
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", wrong_rows),
                       "/params/table: expected a 2x4 matrix, got 3x4");
  Json wrong_cols = table_2d("linear");
  wrong_cols["breakpoints_2"] = {0.0, 1.0, 2.0, 3.0, 4.0};
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", wrong_cols), "expected a 3x5 matrix, got 3x4");
  Json decreasing = table_2d("linear");
  decreasing["breakpoints_2"] = {0.0, 1.0, 0.5, 4.0};
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", decreasing),
                       "/params/breakpoints_2/2: breakpoints must be strictly increasing");
  Json one = table_2d("linear");
  one["breakpoints_1"] = {0.0};
  one["table"] = {{1.0, 2.0, 3.0, 4.0}};
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", one),
                       "/params/breakpoints_1: expected at least 2 breakpoints, got 1");
  Json ragged = table_2d("linear");
  ragged["table"][1] = {1.0, 2.0};
  EXPECT_DIAGRAM_ERROR(make_block("LookupTable2D", ragged), "/params/table/1: expected a row of 4");
  EXPECT_REJECTS_UNKNOWN_PARAMETER("LookupTable2D", table_2d("linear"));
}

// --- Through the Simulator ----------------------------------------------------------------

// x1' = f(t), f linear through (0, 0), (1, 2), (2, 1), (4, 1), clipped: x1 is the area under
// the polyline (a quadratic in each segment); x2' = g(t, 0.5) with g = u1 + u2 on a 2-D grid
// (bilinear, linear extrapolation past t = 2): x2 = t^2 / 2 + t / 2. CVODE steps over the
// kinks at t = 1, 2 (no zero crossings), at rtol 1e-11.
TEST(LookupTablesInADiagram, IntegralsOfTabulatedFunctions) {
  DiagramBuilder b;
  b.add("clock", make_block("Clock", Json::object()));
  b.add("f", make_block("LookupTable1D", {{"breakpoints", {0.0, 1.0, 2.0, 4.0}},
                                          {"table", {0.0, 2.0, 1.0, 1.0}},
                                          {"extrapolation", "clip"}}));
  b.add("x1", make_block("Integrator", Json::object()));
  b.add("half", make_block("Constant", {{"value", 0.5}}));
  b.add("g", make_block("LookupTable2D", {{"breakpoints_1", {0.0, 2.0}},
                                          {"breakpoints_2", {0.0, 1.0}},
                                          {"table", {{0.0, 1.0}, {2.0, 3.0}}}}));
  b.add("x2", make_block("Integrator", Json::object()));
  testing::connect_all(b, {{"clock.y", "f.u"},
                           {"f.y", "x1.u"},
                           {"clock.y", "g.u1"},
                           {"half.y", "g.u2"},
                           {"g.y", "x2.u"}});
  const testing::DiagramRun run =
      testing::run_tight(std::move(b), 5.0, {{"x1", "x1.y"}, {"x2", "x2.y"}});
  ASSERT_EQ(run.result.status, RunResult::Status::kCompleted) << run.result.message;
  const MemorySink& sink = run.sink;
  auto area = [](double t) {
    if (t <= 1) return t * t;                            // f = 2t
    if (t <= 2) return 1 + (t - 1) * (2 + (3 - t)) / 2;  // f = 3 - t
    return 1 + 1.5 + (t - 2);                            // f = 1
  };
  const auto x1 = sink.column("x1"), x2 = sink.column("x2");
  ASSERT_EQ(sink.times().size(), 101u);
  for (std::size_t k = 0; k < sink.times().size(); ++k) {
    const double t = sink.times()[k];
    EXPECT_NEAR(x1[k], area(t), 1e-8) << t;
    EXPECT_NEAR(x2[k], t * t / 2 + t / 2, 1e-8) << t;
  }
}

}  // namespace
}  // namespace flotilla::lookup_table_test
