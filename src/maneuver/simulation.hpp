#pragma once
/// Time integration of one maneuver: Dormand–Prince 5(4) (contract A) between the kinks of the
/// actuator profiles, events located on the dense output (heading crossings, yaw-rate zeros...),
/// uniform output samples, and controller callbacks that give rudder and rpm orders.
#include "vtank/maneuver/actuator.hpp"
#include "vtank/maneuver/ship_model.hpp"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace vtank::maneuver {

/// Integration and output settings.
struct SimulationOptions {
  double rtol = 1e-9;             ///< relative tolerance of the adaptive stepper
  double atol = 1e-9;             ///< absolute tolerance (state units: m, rad, m/s, rad/s)
  double max_step = 0.0;          ///< s; 0 = L/U0 (at most one ship length per step)
  double output_interval = 0.0;   ///< s; 0 = 0.5 s for L < 50 m (model scale), else 5 s
  double event_tolerance = 1e-10; ///< s, event-time accuracy
  bool timeseries = true;         ///< record uniform output samples (off for sweeps/benchmarks)
  double max_time = 0.0;          ///< s; 0 = 400 L/U0 (RunError when a maneuver does not finish)
};

/// One output sample (SI, rad; body loads about midship).
struct Sample {
  double t = 0.0;
  State y = State::Zero();
  double delta = 0.0, delta_cmd = 0.0, n = 0.0;
  LoadBreakdown loads;
};

/// A located event.
struct EventRecord {
  std::string name;
  double t = 0.0;
  State y = State::Zero();
  double delta = 0.0;
};

/// What an event function measures: g(t, y) = quantity − target.
enum class EventKind {
  heading,      ///< ψ − target (rad)
  yaw_rate,     ///< r − target (rad/s)
  earth_y_rate, ///< dy_earth/dt − target (m/s): extremes of the lateral deviation
  surge,        ///< u − target (m/s)
  speed         ///< U − target (m/s)
};

class Simulation;

/// Drives a maneuver: gives orders at the start, at events and at chosen times.
class Controller {
public:
  virtual ~Controller() = default;
  virtual void start(Simulation &sim) = 0;
  /// Event `id` (from Simulation::add_event) located at (t, y).
  virtual void on_event(Simulation &sim, int id, const EventRecord &event) = 0;
  /// Next time (> t) at which on_time() must be called (infinity: none).
  [[nodiscard]] virtual double next_time(double /*t*/) const {
    return std::numeric_limits<double>::infinity();
  }
  virtual void on_time(Simulation & /*sim*/, double /*t*/) {}
};

/// Integrates the ship model from a straight steady approach.
class Simulation {
public:
  /// Starts at t = 0 in straight motion at U0 (m/s) with revolutions n0 (rev/s), rudder at δ0.
  Simulation(const ShipModel &model, const SimulationOptions &options, double U0, double n0,
             double delta0 = 0.0);

  /// Rudder order (rad, clamped to the steering gear's limit) at the current time.
  void order_rudder(double delta);
  /// Revolutions order (rev/s) at the current time; the engine follows at its rate.
  void order_rpm(double n);
  /// Adds an event; `name` labels it in the records. Returns its id. `once`: removed after firing.
  int add_event(std::string name, EventKind kind, double target, int direction, bool once = true);
  void remove_event(int id);
  /// Ends the run after the current callback.
  void stop() { stopped_ = true; }
  /// Records a named event at the current time/state (e.g. "rudder_order").
  void record(std::string name);

  /// Runs until the controller stops it; RunError after options.max_time.
  void run(Controller &controller);

  [[nodiscard]] double t() const { return t_; }
  [[nodiscard]] const State &y() const { return y_; }
  [[nodiscard]] double U0() const { return U0_; }
  [[nodiscard]] double rudder(double t) const { return rudder_.value(t); }
  [[nodiscard]] double rudder_command() const { return rudder_.commanded(); }
  [[nodiscard]] double rpm(double t) const { return engine_.value(t); }
  [[nodiscard]] const ShipModel &model() const { return model_; }
  [[nodiscard]] const SimulationOptions &options() const { return options_; }
  [[nodiscard]] const std::vector<Sample> &samples() const { return samples_; }
  [[nodiscard]] const std::vector<EventRecord> &events() const { return events_; }
  [[nodiscard]] long n_steps() const { return n_steps_; }
  /// dy/dt at the current state.
  [[nodiscard]] State derivative() const;
  /// A sample (with loads) at the current time and state.
  [[nodiscard]] Sample sample_now() const;

private:
  struct Event {
    int id;
    std::string name;
    EventKind kind;
    double target;
    int direction;
    bool once;
  };
  [[nodiscard]] double g(const Event &e, const State &y) const;
  [[nodiscard]] Sample make_sample(double t, const State &y) const;

  const ShipModel &model_;
  SimulationOptions options_;
  double U0_;
  Actuator rudder_, engine_;
  double t_ = 0.0;
  State y_;
  std::vector<Event> active_;
  std::vector<EventRecord> events_;
  std::vector<Sample> samples_;
  int next_id_ = 0;
  bool stopped_ = false;
  long n_steps_ = 0;
};

} // namespace vtank::maneuver
