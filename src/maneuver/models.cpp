#include "vtank/maneuver/models.hpp"

#include "vtank/maneuver/mmg_hull.hpp"
#include "vtank/maneuver/polynomial_hull.hpp"
#include "vtank/maneuver/wageningen_b.hpp"

#include "vtank/core/error.hpp"

namespace vtank::maneuver {
namespace {

config::Schema<MmgHullParams> mmg_hull_schema() {
  config::Schema<MmgHullParams> s("mmg hull",
                                  "MMG hull derivatives (Yasukawa & Yoshimura 2015, eq. 7-9); "
                                  "forces by 1/2 rho L d U^2, moments by 1/2 rho L^2 d U^2");
  s.number("R0", &MmgHullParams::R0).doc("straight-ahead resistance coefficient R'_0");
  const std::pair<const char *, double MmgHullParams::*> terms[] = {
      {"X_vv", &MmgHullParams::X_vv},   {"X_vr", &MmgHullParams::X_vr},
      {"X_rr", &MmgHullParams::X_rr},   {"X_vvvv", &MmgHullParams::X_vvvv},
      {"Y_v", &MmgHullParams::Y_v},     {"Y_r", &MmgHullParams::Y_r},
      {"Y_vvv", &MmgHullParams::Y_vvv}, {"Y_vvr", &MmgHullParams::Y_vvr},
      {"Y_vrr", &MmgHullParams::Y_vrr}, {"Y_rrr", &MmgHullParams::Y_rrr},
      {"N_v", &MmgHullParams::N_v},     {"N_r", &MmgHullParams::N_r},
      {"N_vvv", &MmgHullParams::N_vvv}, {"N_vvr", &MmgHullParams::N_vvr},
      {"N_vrr", &MmgHullParams::N_vrr}, {"N_rrr", &MmgHullParams::N_rrr}};
  for (const auto &[key, member] : terms) {
    s.number(key, member).defaults(0.0).doc(std::string("hull derivative ") + key + "'");
  }
  return s;
}

struct TermInput {
  double coefficient = 0.0;
  int u = 0, v = 0, r = 0, phi = 0;
  std::string abs;
};

struct PolynomialHullInput {
  std::string speed_reference, u_variable;
  std::vector<TermInput> X, Y, N, K;
};

config::Schema<TermInput> term_schema() {
  config::Schema<TermInput> s("term", "one term C u'^u v'^v r'^r phi^phi");
  s.number("coefficient", &TermInput::coefficient).doc("coefficient C");
  s.integer("u", &TermInput::u).range(0, 8).defaults(0).doc("power of u'");
  s.integer("v", &TermInput::v).range(0, 8).defaults(0).doc("power of v'");
  s.integer("r", &TermInput::r).range(0, 8).defaults(0).doc("power of r'");
  s.integer("phi", &TermInput::phi).range(0, 8).defaults(0).doc("power of the roll angle (rad)");
  s.text("abs", &TermInput::abs)
      .defaults("")
      .doc("variables entering as |x| in one of their powers, e.g. \"v\" or \"v,r\"");
  return s;
}

config::Schema<PolynomialHullInput> polynomial_hull_schema() {
  config::Schema<PolynomialHullInput> s(
      "polynomial hull", "General polynomial (Abkowitz/derivative) hull model from captive tests");
  s.text("speed_reference", &PolynomialHullInput::speed_reference)
      .one_of({"U", "U0"})
      .defaults("U")
      .doc(
          "speed that makes velocities and forces non-dimensional: instantaneous U or approach U0");
  s.text("u_variable", &PolynomialHullInput::u_variable)
      .one_of({"u", "du"})
      .defaults("u")
      .doc("surge variable: u' = u/U_ref or du' = (u - U0)/U_ref");
  for (const auto &[key, member] :
       {std::pair{"X", &PolynomialHullInput::X}, std::pair{"Y", &PolynomialHullInput::Y},
        std::pair{"N", &PolynomialHullInput::N}, std::pair{"K", &PolynomialHullInput::K}}) {
    s.tables(key, member, term_schema()).doc(std::string("terms of ") + key + "'");
  }
  return s;
}

PolynomialTerm to_term(const TermInput &in) {
  PolynomialTerm t;
  t.coefficient = in.coefficient;
  t.u = in.u, t.v = in.v, t.r = in.r, t.phi = in.phi;
  // "v", "v,r", "u, phi": comma-separated variable names.
  std::string item;
  const auto flush = [&] {
    if (item == "u") {
      t.abs_u = true;
    } else if (item == "v") {
      t.abs_v = true;
    } else if (item == "r") {
      t.abs_r = true;
    } else if (item == "phi") {
      t.abs_phi = true;
    } else if (!item.empty()) {
      throw InputError("polynomial hull term: abs lists '" + item +
                       "'; allowed: u, v, r, phi (comma-separated)");
    }
    item.clear();
  };
  for (char c : in.abs) {
    if (c == ',') {
      flush();
    } else if (c != ' ') {
      item += c;
    }
  }
  flush();
  return t;
}

std::shared_ptr<PolynomialHull> make_polynomial_hull(const PolynomialHullInput &in) {
  PolynomialHullParams p;
  p.speed_reference = in.speed_reference == "U0"
                          ? PolynomialHullParams::SpeedReference::approach
                          : PolynomialHullParams::SpeedReference::instantaneous;
  p.u_variable = in.u_variable == "du" ? PolynomialHullParams::SurgeVariable::perturbation
                                       : PolynomialHullParams::SurgeVariable::ratio;
  for (const auto &[from, to] : {std::pair{&in.X, &p.X}, std::pair{&in.Y, &p.Y},
                                 std::pair{&in.N, &p.N}, std::pair{&in.K, &p.K}}) {
    for (const auto &t : *from) {
      to->push_back(to_term(t));
    }
  }
  return std::make_shared<PolynomialHull>(std::move(p));
}

struct PolynomialKtInput {
  std::vector<double> k;
};
struct TableKtInput {
  std::vector<double> J, KT, beta, CT_star;
};

} // namespace

void register_builtin_hull_models(Registry<HullModel> &registry) {
  registry.add<MmgHull>("mmg", "MMG 3-DOF hull (Yasukawa & Yoshimura 2015)", mmg_hull_schema(),
                        [](const MmgHullParams &p) { return std::make_shared<MmgHull>(p); });
  registry.add<PolynomialHull>("polynomial",
                               "Polynomial hull: any terms in u', v', r', phi (captive tests)",
                               polynomial_hull_schema(), make_polynomial_hull);
}

void register_builtin_open_water_models(Registry<OpenWaterModel> &registry) {
  config::Schema<PolynomialKtInput> poly("polynomial K_T", "K_T = sum k_i J^i");
  poly.numbers("k", &PolynomialKtInput::k).doc("coefficients k_0, k_1, ... of J^0, J^1, ...");
  registry.add<PolynomialKt>(
      "polynomial", "K_T polynomial in J (MMG: k0 + k1 J + k2 J^2)", poly,
      [](const PolynomialKtInput &p) { return std::make_shared<PolynomialKt>(p.k); });
  config::Schema<TableKtInput> table("table K_T",
                                     "K_T(J) table, optional four-quadrant C_T*(beta) table");
  table.numbers("J", &TableKtInput::J).doc("advance ratios, strictly increasing");
  table.numbers("KT", &TableKtInput::KT).doc("thrust coefficients at J");
  table.numbers("beta_deg", &TableKtInput::beta)
      .unit("deg")
      .defaults(std::vector<double>{})
      .doc("hydrodynamic pitch angles atan2(V_A, 0.7 pi n D), ascending over -180..180");
  table.numbers("CT_star", &TableKtInput::CT_star)
      .defaults(std::vector<double>{})
      .doc("four-quadrant thrust coefficient T / (1/2 rho (V_A^2 + (0.7 pi n D)^2) pi D^2/4)");
  registry.add<TableKt>("table", "K_T by linear interpolation (four-quadrant optional)", table,
                        [](const TableKtInput &p) {
                          return std::make_shared<TableKt>(p.J, p.KT, p.beta, p.CT_star);
                        });
  config::Schema<WageningenBParams> b("Wageningen B-series",
                                      "Oosterveld & van Oossanen (1975) polynomials");
  b.integer("Z", &WageningenBParams::Z).range(2, 7).doc("number of blades");
  b.number("P_D", &WageningenBParams::P_D).range(0.5, 1.4).doc("pitch ratio P/D");
  b.number("AE_A0", &WageningenBParams::AE_A0).range(0.3, 1.05).doc("blade area ratio");
  b.boolean("reynolds_correction", &WageningenBParams::reynolds_correction)
      .defaults(true)
      .doc("apply the Reynolds-number correction for Rn > 2e6");
  registry.add<WageningenB>(
      "wageningen_b", "Wageningen B-series K_T with Reynolds correction", b,
      [](const WageningenBParams &p) { return std::make_shared<WageningenB>(p); });
}

void register_builtin_rudder_models(Registry<MmgRudder> &registry) {
  config::Schema<MmgRudderParams> s("mmg rudder", "MMG rudder (Yasukawa & Yoshimura 2015)");
  s.number("A_R", &MmgRudderParams::A_R).unit("m^2").positive().doc("rudder area");
  s.number("H_R", &MmgRudderParams::H_R).unit("m").positive().doc("rudder span");
  s.number("f_alpha", &MmgRudderParams::f_alpha)
      .doc("normal-force gradient; Fujii's 6.13 Lambda/(Lambda + 2.25) if absent");
  s.number("t_R", &MmgRudderParams::t_R).range(0, 1).doc("steering resistance deduction t_R");
  s.number("a_H", &MmgRudderParams::a_H).doc("rudder force increase factor a_H");
  s.number("x_H", &MmgRudderParams::x_H).doc("x'_H, position of the additional force, by L");
  s.number("x_R", &MmgRudderParams::x_R).defaults(-0.5).doc("x'_R, rudder position, by L");
  s.number("gamma_R_neg", &MmgRudderParams::gamma_R_neg).doc("gamma_R for beta_R < 0");
  s.number("gamma_R_pos", &MmgRudderParams::gamma_R_pos).doc("gamma_R for beta_R > 0");
  s.number("l_R", &MmgRudderParams::l_R).doc("l'_R, effective longitudinal position, by L");
  s.number("epsilon", &MmgRudderParams::epsilon).positive().doc("(1 - w_R)/(1 - w_P)");
  s.number("kappa", &MmgRudderParams::kappa).doc("propeller slipstream factor kappa");
  s.number("y", &MmgRudderParams::y).unit("m").defaults(0.0).doc("lateral position (twin)");
  s.number("z", &MmgRudderParams::z).unit("m").defaults(0.0).doc("depth of centre of effort");
  s.integer("propeller", &MmgRudderParams::propeller)
      .defaults(0)
      .doc("index of the propeller ahead of the rudder");
  registry.add<MmgRudder>("mmg", "MMG rudder with f_alpha given or from Fujii's formula", s,
                          [](const MmgRudderParams &p) { return std::make_shared<MmgRudder>(p); });
}

const Registry<HullModel> &hull_models() {
  static const Registry<HullModel> registry = [] {
    Registry<HullModel> r("hull model");
    register_builtin_hull_models(r);
    return r;
  }();
  return registry;
}

const Registry<OpenWaterModel> &open_water_models() {
  static const Registry<OpenWaterModel> registry = [] {
    Registry<OpenWaterModel> r("propeller open-water model");
    register_builtin_open_water_models(r);
    return r;
  }();
  return registry;
}

const Registry<MmgRudder> &rudder_models() {
  static const Registry<MmgRudder> registry = [] {
    Registry<MmgRudder> r("rudder model");
    register_builtin_rudder_models(r);
    return r;
  }();
  return registry;
}

const Registry<Maneuver> &maneuver_types() {
  static const Registry<Maneuver> registry = [] {
    Registry<Maneuver> r("maneuver");
    register_builtin_maneuvers(r);
    return r;
  }();
  return registry;
}

} // namespace vtank::maneuver
