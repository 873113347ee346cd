// Case-file declarations of the maneuver types (contract B): one schema per type over a common
// input struct, converted to the maneuver's parameters by its factory.
#include "vtank/maneuver/models.hpp"
#include "vtank/maneuver/pull_out.hpp"
#include "vtank/maneuver/schedule.hpp"
#include "vtank/maneuver/spiral.hpp"
#include "vtank/maneuver/stopping.hpp"
#include "vtank/maneuver/turning_circle.hpp"
#include "vtank/maneuver/zigzag.hpp"

namespace vtank::maneuver {
namespace {

struct ManeuverInput {
  std::string name;
  std::optional<double> approach_speed, helm_rate, rpm;
  double rudder_angle = 0.0, heading_change = 0.0;
  std::optional<double> heading_angle;
  std::string side;
  int executes = 5;
  std::vector<double> rudder_angles, r_prime, rudder_times, rpm_times, rpm_values;
  double hold_time = 0.0, turn_time = 0.0, pull_out_time = 0.0, astern_rpm_ratio = -1.0;
  double duration = 0.0;

  [[nodiscard]] ManeuverCommon common() const { return {name, approach_speed, helm_rate, rpm}; }
};

using S = config::Schema<ManeuverInput>;

S base(const std::string &type, const std::string &doc) {
  S s(type, doc);
  s.text("name", &ManeuverInput::name).doc("output folder name, unique in the case");
  s.number("approach_speed", &ManeuverInput::approach_speed)
      .unit("m/s")
      .doc("approach speed U0; default the ship's approach_speed");
  s.number("helm_rate_deg_s", &ManeuverInput::helm_rate)
      .unit("deg/s")
      .doc("rudder rate; default the ship's steering gear rate");
  s.number("rpm", &ManeuverInput::rpm)
      .unit("rpm")
      .doc("fixed propeller revolutions; default the ship's engine (self-propulsion point)");
  return s;
}

void side(S &s) {
  s.text("side", &ManeuverInput::side)
      .one_of({"starboard", "port"})
      .defaults("starboard")
      .doc("side of the (first) rudder order");
}

} // namespace

void register_builtin_maneuvers(Registry<Maneuver> &registry) {
  {
    S s = base("turning_circle", "Turning circle (ITTC 7.5-04-02-01, IMO MSC.137(76) 5.3.1)");
    s.number("rudder_angle_deg", &ManeuverInput::rudder_angle)
        .unit("deg")
        .range(0, 90)
        .defaults(35.0)
        .doc("rudder angle");
    side(s);
    s.number("heading_change_deg", &ManeuverInput::heading_change)
        .unit("deg")
        .at_least(90)
        .defaults(540.0)
        .doc("run until this heading change");
    registry.add<TurningCircle>("turning_circle", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<TurningCircle>(
          TurningCircleParams{in.common(), in.rudder_angle, in.side, in.heading_change});
    });
  }
  {
    S s = base("zigzag", "Zigzag a/b (IMO MSC.137(76) 5.3.3)");
    s.number("rudder_angle_deg", &ManeuverInput::rudder_angle)
        .unit("deg")
        .range(0, 90)
        .defaults(10.0)
        .doc("rudder angle a");
    s.number("heading_angle_deg", &ManeuverInput::heading_angle)
        .unit("deg")
        .doc("heading change b at which the rudder is reversed; default a");
    side(s);
    s.integer("executes", &ManeuverInput::executes)
        .at_least(2)
        .defaults(5)
        .doc("number of rudder orders including the first");
    registry.add<Zigzag>("zigzag", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<Zigzag>(
          ZigzagParams{in.common(), in.rudder_angle, in.heading_angle, in.side, in.executes});
    });
  }
  {
    S s = base("spiral", "Direct (Dieudonne) spiral: rudder angles held until steady");
    s.numbers("rudder_angles_deg", &ManeuverInput::rudder_angles)
        .unit("deg")
        .defaults(std::vector<double>{20,  15,  10, 5,  2,  1, 0, -1, -2, -5, -10, -15, -20,
                                      -15, -10, -5, -2, -1, 0, 1, 2,  5,  10, 15,  20})
        .doc("rudder angles in test order");
    s.number("hold_time", &ManeuverInput::hold_time)
        .unit("s")
        .non_negative()
        .defaults(0.0)
        .doc("time per angle; 0 = 60 L/U0");
    registry.add<Spiral>("spiral", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<Spiral>(SpiralParams{in.common(), in.rudder_angles, in.hold_time});
    });
  }
  {
    S s = base("reverse_spiral", "Reverse (Bech) spiral as the steady-turning equilibrium");
    s.numbers("r_prime", &ManeuverInput::r_prime)
        .defaults(std::vector<double>{-0.8, -0.6, -0.4, -0.3, -0.2, -0.15, -0.1, -0.05, -0.02, 0.0,
                                      0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8})
        .doc("non-dimensional yaw rates r' = r L/U, ascending");
    registry.add<ReverseSpiral>("reverse_spiral", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<ReverseSpiral>(ReverseSpiralParams{in.common(), in.r_prime});
    });
  }
  {
    S s = base("pull_out", "Pull-out test: rudder to midships from a steady turn");
    s.number("rudder_angle_deg", &ManeuverInput::rudder_angle)
        .unit("deg")
        .range(0, 90)
        .defaults(20.0)
        .doc("rudder angle of the initial turn");
    side(s);
    s.number("turn_time", &ManeuverInput::turn_time)
        .unit("s")
        .non_negative()
        .defaults(0.0)
        .doc("turning time before the pull-out; 0 = 60 L/U0");
    s.number("pull_out_time", &ManeuverInput::pull_out_time)
        .unit("s")
        .non_negative()
        .defaults(0.0)
        .doc("time after the pull-out; 0 = 40 L/U0");
    registry.add<PullOut>("pull_out", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<PullOut>(
          PullOutParams{in.common(), in.rudder_angle, in.side, in.turn_time, in.pull_out_time});
    });
  }
  {
    S s = base("initial_turning", "Initial turning test (IMO MSC.137(76) 5.3.2)");
    s.number("rudder_angle_deg", &ManeuverInput::rudder_angle)
        .unit("deg")
        .range(0, 90)
        .defaults(10.0)
        .doc("rudder angle");
    s.number("heading_change_deg", &ManeuverInput::heading_change)
        .unit("deg")
        .positive()
        .defaults(10.0)
        .doc("heading change that ends the test");
    side(s);
    registry.add<InitialTurning>("initial_turning", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<InitialTurning>(
          InitialTurningParams{in.common(), in.rudder_angle, in.heading_change, in.side});
    });
  }
  {
    S s =
        base("stopping", "Crash stop (IMO MSC.137(76) 5.3.4); needs four-quadrant propeller data");
    s.number("astern_rpm_ratio", &ManeuverInput::astern_rpm_ratio)
        .at_most(0)
        .defaults(-1.0)
        .doc("astern revolutions as a fraction of the approach revolutions");
    registry.add<Stopping>("stopping", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<Stopping>(StoppingParams{in.common(), in.astern_rpm_ratio});
    });
  }
  {
    S s = base("schedule", "Rudder and rpm orders at given times");
    s.number("duration", &ManeuverInput::duration).unit("s").positive().doc("simulated time");
    s.numbers("rudder_times", &ManeuverInput::rudder_times)
        .unit("s")
        .defaults(std::vector<double>{})
        .doc("times of the rudder orders");
    s.numbers("rudder_angles_deg", &ManeuverInput::rudder_angles)
        .unit("deg")
        .defaults(std::vector<double>{})
        .doc("ordered rudder angles");
    s.numbers("rpm_times", &ManeuverInput::rpm_times)
        .unit("s")
        .defaults(std::vector<double>{})
        .doc("times of the rpm orders");
    s.numbers("rpm_values", &ManeuverInput::rpm_values)
        .unit("rpm")
        .defaults(std::vector<double>{})
        .doc("ordered revolutions");
    registry.add<Schedule>("schedule", s.doc(), s, [](const ManeuverInput &in) {
      return std::make_shared<Schedule>(ScheduleParams{in.common(), in.duration, in.rudder_times,
                                                       in.rudder_angles, in.rpm_times,
                                                       in.rpm_values});
    });
  }
}

} // namespace vtank::maneuver
