#include "vtank/maneuver/ship_schema.hpp"

#include "vtank/core/error.hpp"
#include "vtank/maneuver/mmg_hull.hpp"
#include "vtank/maneuver/models.hpp"

#include <cmath>
#include <limits>

namespace vtank::maneuver {
namespace {

using Def = ShipDefinition;

config::Schema<Def::RollInput> roll_schema() {
  config::Schema<Def::RollInput> s("roll", "4-DOF roll data (optional)");
  s.boolean("enabled", &Def::RollInput::enabled).defaults(false).doc("simulate roll (4-DOF)");
  s.number("GM", &Def::RollInput::GM).unit("m").defaults(0.0).doc("metacentric height GM");
  s.number("z_G", &Def::RollInput::z_G).unit("m").defaults(0.0).doc("G above the waterline");
  s.number("k_xx", &Def::RollInput::k_xx).defaults(0.4).doc("roll radius of gyration by B");
  s.number("J_x", &Def::RollInput::J_x_prime)
      .defaults(0.0)
      .doc("roll added inertia by 1/2 rho L^4 d");
  s.number("damping_ratio", &Def::RollInput::damping_ratio)
      .non_negative()
      .defaults(0.05)
      .doc("linear roll damping, fraction of critical");
  return s;
}

config::Schema<Def::PropellerInput> propeller_schema() {
  using P = Def::PropellerInput;
  config::Schema<P> s("propeller", "Propeller with the MMG wake model (Yasukawa & Yoshimura 2015)");
  s.number("D", &P::D).unit("m").positive().doc("diameter");
  s.number("t_P", &P::t_P).range(0, 0.99).doc("thrust deduction factor");
  s.number("w_P0", &P::w_P0).range(0, 0.99).doc("wake fraction in straight motion");
  s.number("x_P", &P::x_P).defaults(-0.48).doc("x'_P, longitudinal position by L");
  s.number("C1", &P::C1).defaults(2.0).doc("wake change coefficient C_1");
  s.number("C2_pos", &P::C2_pos).defaults(1.6).doc("C_2 for beta_P > 0");
  s.number("C2_neg", &P::C2_neg).defaults(1.1).doc("C_2 for beta_P < 0");
  s.number("y", &P::y).unit("m").defaults(0.0).doc("lateral position (twin screws)");
  s.model("open_water", &P::open_water, open_water_models()).doc("open-water characteristics");
  return s;
}

config::Schema<SteeringGear> steering_schema() {
  config::Schema<SteeringGear> s("steering", "Steering gear");
  s.number("max_angle_deg", &SteeringGear::max_angle)
      .unit("deg")
      .range(0, 90)
      .defaults(35.0)
      .doc("largest rudder angle");
  s.number("rate_deg_s", &SteeringGear::rate).unit("deg/s").positive().doc("helm rate");
  s.number("delay", &SteeringGear::delay).unit("s").non_negative().defaults(0.0).doc("dead time");
  return s;
}

config::Schema<Def::EngineInput> engine_schema() {
  using E = Def::EngineInput;
  config::Schema<E> s("engine", "Propeller revolutions");
  s.text("mode", &E::mode)
      .one_of({"self_propulsion", "constant"})
      .defaults("self_propulsion")
      .doc("self_propulsion: rpm balancing the resistance at the approach speed; constant: rpm");
  s.number("rpm", &E::rpm).unit("rpm").non_negative().defaults(0.0).doc("revolutions (constant)");
  s.number("rate", &E::rate)
      .non_negative()
      .defaults(0.0)
      .doc("rate of rpm change for orders, rev/s^2; 0 = instantaneous");
  return s;
}

config::Schema<Def> make_ship_schema() {
  config::Schema<Def> s("ship",
                        "Ship definition: particulars, hull, propellers, rudders, steering, "
                        "engine (MMG axes: midship origin, x forward, y starboard)");
  s.text("name", &Def::name).doc("ship name");
  s.text("citation", &Def::citation).doc("literature source of the data (required)");
  s.number("scale", &Def::scale).positive().defaults(1.0).doc("scale ratio lambda (1 = full)");
  s.number("L", &Def::L).unit("m").positive().doc("length between perpendiculars");
  s.number("B", &Def::B).unit("m").positive().doc("breadth");
  s.number("d", &Def::d).unit("m").positive().doc("draught");
  s.number("displacement", &Def::displacement).unit("m^3").positive().doc("displaced volume");
  s.number("x_G", &Def::x_G).unit("m").defaults(0.0).doc("centre of gravity ahead of midship");
  s.number("rho", &Def::rho).unit("kg/m^3").positive().defaults(1025.0).doc("water density");
  s.number("nu", &Def::nu).unit("m^2/s").positive().defaults(1.188e-6).doc("kinematic viscosity");
  s.number("k_zz", &Def::k_zz).positive().defaults(0.25).doc("yaw radius of gyration by L");
  s.number("m_x", &Def::m_x).doc("m'_x, surge added mass by 1/2 rho L^2 d");
  s.number("m_y", &Def::m_y).doc("m'_y, sway added mass by 1/2 rho L^2 d");
  s.number("J_z", &Def::J_z).doc("J'_z, yaw added inertia by 1/2 rho L^4 d");
  s.number("wetted_surface", &Def::wetted_surface).unit("m^2").doc("for friction scaling");
  s.number("approach_speed", &Def::approach_speed)
      .unit("m/s")
      .positive()
      .doc("default approach speed U0");
  s.table("roll", &Def::roll, roll_schema());
  s.model("hull", &Def::hull, hull_models()).doc("hull force model");
  s.tables("propellers", &Def::propellers, propeller_schema()).required().doc("propellers");
  s.models("rudders", &Def::rudders, rudder_models()).doc("rudders");
  s.table("steering", &Def::steering, steering_schema());
  s.table("engine", &Def::engine, engine_schema());
  return s;
}

} // namespace

const config::Schema<ShipDefinition> &ship_schema() {
  static const config::Schema<ShipDefinition> schema = make_ship_schema();
  return schema;
}

Ship build_ship(const ShipDefinition &d) {
  Ship s;
  Particulars &p = s.particulars;
  p.name = d.name, p.citation = d.citation, p.scale = d.scale;
  p.L = d.L, p.B = d.B, p.d = d.d, p.displacement = d.displacement, p.x_G = d.x_G;
  p.rho = d.rho, p.nu = d.nu, p.k_zz = d.k_zz;
  p.m_x_prime = d.m_x, p.m_y_prime = d.m_y, p.J_z_prime = d.J_z;
  p.wetted_surface = d.wetted_surface;
  if (d.roll.enabled) {
    p.roll = Particulars::Roll{d.roll.GM, d.roll.z_G, d.roll.k_xx, d.roll.J_x_prime,
                               d.roll.damping_ratio};
  }
  s.hull = d.hull;
  for (const auto &in : d.propellers) {
    PropellerParams pp;
    pp.D = in.D, pp.t_P = in.t_P, pp.w_P0 = in.w_P0, pp.x_P = in.x_P;
    pp.C1 = in.C1, pp.C2_pos = in.C2_pos, pp.C2_neg = in.C2_neg, pp.y = in.y;
    pp.open_water = in.open_water;
    s.propellers.emplace_back(pp);
  }
  for (const auto &r : d.rudders) {
    s.rudders.push_back(*r);
  }
  s.steering = d.steering;
  s.engine.mode =
      d.engine.mode == "constant" ? Engine::Mode::constant : Engine::Mode::self_propulsion;
  s.engine.n = d.engine.rpm;
  s.engine.rate = d.engine.rate > 0.0 ? d.engine.rate : std::numeric_limits<double>::infinity();
  s.approach_speed = d.approach_speed;
  s.validate();
  return s;
}

double ittc57_friction(double Re) {
  const double l = std::log10(Re) - 2.0;
  return 0.075 / (l * l);
}

Ship froude_scale(const Ship &ship, double new_scale, double rho, double nu) {
  const Particulars &a = ship.particulars;
  if (!(new_scale > 0.0)) {
    throw InputError("scale ratio must be positive");
  }
  const double k = a.scale / new_scale; // length factor old -> new
  const double sk = std::sqrt(k);
  Ship s = ship;
  Particulars &b = s.particulars;
  b.scale = new_scale;
  b.L *= k, b.B *= k, b.d *= k, b.x_G *= k;
  b.displacement *= k * k * k;
  b.rho = rho, b.nu = nu;
  if (a.wetted_surface) {
    b.wetted_surface = *a.wetted_surface * k * k;
  }
  if (b.roll) {
    b.roll->GM *= k, b.roll->z_G *= k;
  }
  s.approach_speed = ship.approach_speed * sk;
  s.steering.rate /= sk;
  s.steering.delay *= sk;
  s.engine.n /= sk;
  s.engine.rate /= k;
  s.propellers.clear();
  for (const auto &prop : ship.propellers) {
    PropellerParams pp = prop.params();
    pp.D *= k, pp.y *= k;
    s.propellers.emplace_back(pp);
  }
  s.rudders.clear();
  for (const auto &rudder : ship.rudders) {
    MmgRudderParams rp = rudder.params();
    rp.A_R *= k * k, rp.H_R *= k, rp.y *= k, rp.z *= k;
    s.rudders.emplace_back(rp);
  }
  if (const auto *mmg = dynamic_cast<const MmgHull *>(ship.hull.get())) {
    if (!a.wetted_surface) {
      throw InputError("Froude scaling with friction correction needs ship.wetted_surface");
    }
    const double Re_old = ship.approach_speed * a.L / a.nu;
    const double Re_new = s.approach_speed * b.L / b.nu;
    const double dR0 =
        (ittc57_friction(Re_new) - ittc57_friction(Re_old)) * *a.wetted_surface / (a.L * a.d);
    auto hull = std::make_shared<MmgHull>(*mmg);
    hull->add_resistance(dR0);
    s.hull = hull;
  } else if (new_scale != a.scale) {
    throw InputError("Froude scaling with friction correction is implemented for the MMG hull "
                     "only");
  }
  s.validate();
  return s;
}

} // namespace vtank::maneuver
