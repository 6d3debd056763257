#include "generators/formation_log.hpp"

#include <string>
#include <vector>

#include "generators/formation_names.hpp"

namespace flotilla::generators {

namespace {

constexpr double kMetricsWindow = 20.0;  // the "last 20 s" of formation.json's metrics

const char* const kAxes[] = {"u", "v", "r"};

void log_pose(Json& log, const std::string& suffix, const std::string& signal) {
  log["x" + suffix] = element(signal, 0);
  log["y" + suffix] = element(signal, 1);
  log["psi" + suffix] = element(signal, 2);
}

void log_motion(Json& log, int i) {
  const std::string v = vessel_name(i);
  const std::string s = std::to_string(i);
  log_pose(log, s, port(v, "eta"));
  for (int c = 0; c < 3; ++c) log[kAxes[c] + s] = element(port(v, "nu"), c);
  for (int c = 0; c < 3; ++c)
    log["tau" + s + "_" + kAxes[c]] = element(port(v + "/kinetic_law", "tau"), c);
}

void log_norms(Json& log, int i) {
  const std::string v = vessel_name(i);
  const std::string s = std::to_string(i);
  log["wdot_L2_" + s] = port(v + "/wdot_l2", "norm");
  log["nut_L2_" + s] = port(v + "/nut_l2", "norm");
  log["z2_L2_" + s] = port(v + "/z2_l2", "norm");
  log["tau_L2_" + s] = port(v + "/tau_l2", "norm");
}

void log_formation_errors(Json& log) {
  log["z1norm"] = "z1_norm.y";
  log["eF"] = "metrics.formation_error";
  log["eC"] = "metrics.centroid_error";
}

Json metric(const std::string& op, const std::string& column, const std::string& description) {
  return {{"op", op}, {"column", column}, {"description", description}};
}

Json last_window(Json m) {
  m["last"] = kMetricsWindow;
  return m;
}

Json vessel_labels(int vessels) {
  Json labels = Json::array();
  for (int i = 1; i <= vessels; ++i) labels.push_back("vessel " + std::to_string(i));
  return labels;
}

// One final value per vessel of the column prefix + i.
Json per_vessel_final(const std::string& prefix, int vessels, const std::string& description) {
  Json columns = Json::array();
  for (int i = 1; i <= vessels; ++i) columns.push_back(prefix + std::to_string(i));
  return {{"op", "final"},
          {"columns", columns},
          {"labels", vessel_labels(vessels)},
          {"description", description}};
}

Json per_vessel_tau(const std::string& op, int vessels, const std::string& description) {
  Json columns = Json::array();
  for (int i = 1; i <= vessels; ++i) {
    const std::string s = std::to_string(i);
    columns.push_back({"tau" + s + "_u", "tau" + s + "_v", "tau" + s + "_r"});
  }
  return {{"op", op},
          {"columns", columns},
          {"labels", vessel_labels(vessels)},
          {"description", description}};
}

Json vessel1_axes(const std::string& op, const std::string& a, const std::string& b,
                  const std::string& description) {
  Json columns = Json::array();
  for (const char* axis : kAxes) {
    if (b.empty())
      columns.push_back(a + axis);
    else
      columns.push_back({a + axis, b + axis});
  }
  return {{"op", op},
          {"columns", columns},
          {"last", kMetricsWindow},
          {"labels", {"u", "v", "r"}},
          {"description", description}};
}

void add_tracking_metrics(Json& metrics) {
  metrics["z1_final"] = metric("final", "z1norm", "||z_1(t*)||");
  metrics["eF_final"] = metric("final", "eF", "formation error (4) at t*");
  metrics["eF_max_last20"] =
      last_window(metric("max", "eF", "largest formation error (4) over the last 20 s"));
  metrics["eC_max_last20"] =
      last_window(metric("max", "eC", "largest centroid error (5) over the last 20 s"));
}

Json series(const std::string& choice, const std::string& x, const std::string& y,
            const std::string& title) {
  return {{"choice", choice}, {"x", x}, {"y", y}, {"title", title}};
}

// The x-y paths of the leader and every vessel, one panel per choice (the paper's Figure 4).
Json trajectories_figure(int vessels, const std::string& a, const std::string& b) {
  Json panels = Json::array();
  for (const std::string& choice : {a, b}) {
    Json curves = Json::array();
    Json leader = series(choice, "x0", "y0", "leader");
    leader["style"] = "dashed";
    curves.push_back(leader);
    for (int i = 1; i <= vessels; ++i) {
      const std::string s = std::to_string(i);
      curves.push_back(series(choice, "x" + s, "y" + s, "vessel " + s));
    }
    panels.push_back({{"title", choice},
                      {"xlabel", "x [m]"},
                      {"ylabel", "y [m]"},
                      {"aspect", "equal"},
                      {"key", "outside right top"},
                      {"series", curves}});
  }
  return {{"name", "trajectories"},
          {"title", "Formation trajectories in the x-y plane"},
          {"size", {1400, 700}},
          {"layout", {1, 2}},
          {"panels", panels}};
}

Json error_panel(const std::string& column, const std::string& ylabel, const std::string& a,
                 const std::string& b) {
  Json second = series(b, "time", column, b);
  second["style"] = "dashed";
  return {{"title", ylabel},
          {"xlabel", "t [s]"},
          {"ylabel", ylabel},
          {"series", {series(a, "time", column, a), second}}};
}

Json tracking_figure(const std::string& a, const std::string& b) {
  return {{"name", "tracking"},
          {"title", "Surface and formation errors"},
          {"size", {1000, 800}},
          {"layout", {2, 1}},
          {"panels", {error_panel("z1norm", "||z_1||", a, b), error_panel("eF", "e_F [m]", a, b)}}};
}

}  // namespace

Json full_log(int vessels) {
  Json log = Json::object();
  for (int i = 1; i <= vessels; ++i) log_motion(log, i);
  log_formation_errors(log);
  for (int c = 0; c < 3; ++c) log[std::string("f1_") + kAxes[c]] = element("vessel1/kinetics.f", c);
  for (int c = 0; c < 3; ++c)
    log[std::string("fhat1_") + kAxes[c]] = element("vessel1/weights.estimate", c);
  log_pose(log, "0", "leader.eta0");
  for (int i = 1; i <= vessels; ++i) log_norms(log, i);
  for (int c = 0; c < 3; ++c) log[std::string("om1_") + kAxes[c]] = element("vessel1.omega", c);
  for (int c = 0; c < 3; ++c)
    log[std::string("omhat1_") + kAxes[c]] = element("vessel1.omega_used", c);
  return log;
}

Json summary_log() {
  Json log = Json::object();
  log_pose(log, "0", "leader.eta0");
  log_pose(log, "1", "vessel1.eta");
  log_formation_errors(log);
  log["wdot_L2_1"] = "vessel1/wdot_l2.norm";
  return log;
}

Json full_metrics(int vessels) {
  Json metrics = Json::object();
  metrics["wdot_L2"] = per_vessel_final(
      "wdot_L2_", vessels, "||W_hat_dot_i||_L2 over [0, t*] (Frobenius norm inside the integral)");
  metrics["nut_L2"] = per_vessel_final("nut_L2_", vessels, "||nu_tilde_i||_L2 over [0, t*]");
  metrics["z2_L2"] = per_vessel_final("z2_L2_", vessels, "||z_i2||_L2 over [0, t*]");
  metrics["tau_L2"] = per_vessel_final("tau_L2_", vessels, "||tau_i||_L2 over [0, t*]");
  metrics["tau_peak"] =
      per_vessel_tau("max_abs", vessels, "peak |tau_i| per axis [u, v, r] on the 0.01 s grid");
  metrics["tau_tv"] = per_vessel_tau("total_variation", vessels,
                                     "sum_k |tau_i(t_k+1) - tau_i(t_k)|_1 on the 0.01 s grid");
  add_tracking_metrics(metrics);
  metrics["f1_rms_error_last20"] = vessel1_axes(
      "rms_error", "fhat1_", "f1_", "RMS of W_hat^T phi - f for vessel 1 over the last 20 s");
  metrics["f1_rms_last20"] =
      vessel1_axes("rms", "f1_", "", "RMS of the true f of vessel 1 over the last 20 s");
  metrics["om1_rms_error_last20"] = vessel1_axes(
      "rms_error", "omhat1_", "om1_", "RMS of omega_used - omega for vessel 1 over the last 20 s");
  metrics["om1_rms_last20"] =
      vessel1_axes("rms", "om1_", "", "RMS of the true omega of vessel 1 over the last 20 s");
  return metrics;
}

Json summary_metrics() {
  Json metrics = Json::object();
  add_tracking_metrics(metrics);
  metrics["eC_final"] = metric("final", "eC", "centroid error (5) at t*");
  metrics["wdot_L2_1"] = metric("final", "wdot_L2_1", "||W_hat_dot_1||_L2 over [0, t*]");
  return metrics;
}

Json full_figures(int vessels) {
  auto figures_of = [&](const std::string& a, const std::string& b) {
    return Json::array({trajectories_figure(vessels, a, b), tracking_figure(a, b)});
  };
  return {{"adaptation", figures_of("pndsc", "ndsc")},
          {"information", figures_of("velocity", "position")}};
}

}  // namespace flotilla::generators
