#include "vtank/maneuver/output.hpp"

#include "vtank/core/atomic_file.hpp"
#include "vtank/core/error.hpp"
#include "vtank/core/units.hpp"

#include <cmath>
#include <cstdio>

namespace vtank::maneuver {

using units::rad_to_deg;

std::string timeseries_header() {
  return "t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,U_mps,beta_deg,delta_deg,delta_cmd_deg,n_rps,"
         "thrust_N,X_H_N,Y_H_N,N_H_Nm,X_R_N,Y_R_N,N_R_Nm,X_P_N,N_P_Nm,track_m,phi_deg,p_degps";
}

std::string timeseries_csv(const ManeuverResult &result) {
  std::string out = timeseries_header() + "\n";
  char line[768];
  for (const Sample &s : result.samples) {
    const State &y = s.y;
    const auto &L = s.loads;
    std::snprintf(line, sizeof line,
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,"
                  "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  s.t, y[ix], y[iy], rad_to_deg(y[ipsi]), y[iu], y[iv], rad_to_deg(y[ir]), L.U,
                  rad_to_deg(L.beta), rad_to_deg(s.delta), rad_to_deg(s.delta_cmd), s.n, L.thrust,
                  L.hull.X, L.hull.Y, L.hull.N, L.rudder.X, L.rudder.Y, L.rudder.N, L.propeller.X,
                  L.propeller.N, y[is], rad_to_deg(y[iphi]), rad_to_deg(y[ip]));
    out += line;
  }
  return out;
}

namespace {
nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
} // namespace

nlohmann::json metrics_json(const ManeuverResult &r, const Particulars &ship) {
  nlohmann::json j;
  nlohmann::json maneuver = r.parameters;
  maneuver["name"] = r.name;
  maneuver["kind"] = r.type;
  maneuver["approach_speed_mps"] = r.U0;
  maneuver["approach_rpm"] = r.n0 * 60.0;
  j["maneuver"] = maneuver;
  j["ship"] = {{"name", ship.name}, {"L_m", ship.L},  {"B_m", ship.B},
               {"d_m", ship.d},     {"U0_mps", r.U0}, {"scale", ship.scale}};
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto &m : r.metrics) {
    metrics[m.name] = number(m.value);
  }
  j["metrics"] = metrics;
  nlohmann::json imo = nlohmann::json::array();
  for (const auto &c : r.imo) {
    imo.push_back({{"criterion", c.criterion},
                   {"value", number(c.value)},
                   {"limit", number(c.limit)},
                   {"unit", c.unit},
                   {"pass", c.pass}});
  }
  j["imo"] = imo;
  nlohmann::json events = nlohmann::json::array();
  for (const auto &e : r.events) {
    events.push_back({{"name", e.name},
                      {"t_s", e.t},
                      {"x_m", e.y[ix]},
                      {"y_m", e.y[iy]},
                      {"psi_deg", rad_to_deg(e.y[ipsi])},
                      {"delta_deg", rad_to_deg(e.delta)}});
  }
  j["events"] = events;
  if (!r.table_columns.empty()) {
    j["table"] = {{"columns", r.table_columns}, {"rows", r.table_rows}};
  }
  j["solver"] = {{"steps", r.n_steps}};
  return j;
}

void write_maneuver_outputs(const ManeuverResult &result, const Particulars &ship,
                            const std::filesystem::path &dir) {
  const auto folder = dir / result.name;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    throw RunError("cannot create output folder " + folder.string() + ": " + ec.message());
  }
  write_file_atomically(folder / "timeseries.csv", timeseries_csv(result));
  write_file_atomically(folder / "metrics.json", metrics_json(result, ship).dump(2) + "\n");
}

nlohmann::json summary_json(const std::string &title, const std::vector<ManeuverResult> &results,
                            const Particulars &ship) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto &r : results) {
    const auto m = metrics_json(r, ship);
    list.push_back(
        {{"name", r.name}, {"kind", r.type}, {"metrics", m["metrics"]}, {"imo", m["imo"]}});
  }
  return {{"title", title},
          {"ship", {{"name", ship.name}, {"L_m", ship.L}, {"B_m", ship.B}, {"scale", ship.scale}}},
          {"maneuvers", list}};
}

} // namespace vtank::maneuver
