#pragma once
/// Registries of the maneuvering models (contract B): hull ("mmg", "polynomial"), propeller
/// open-water ("polynomial", "table", "wageningen_b"), rudder ("mmg"), and maneuver types.
/// Registration is explicit and happens once, on first use.
#include "vtank/core/registry.hpp"
#include "vtank/maneuver/hull_model.hpp"
#include "vtank/maneuver/maneuver.hpp"
#include "vtank/maneuver/mmg_rudder.hpp"
#include "vtank/maneuver/open_water.hpp"

namespace vtank::maneuver {

const Registry<HullModel> &hull_models();
const Registry<OpenWaterModel> &open_water_models();
const Registry<MmgRudder> &rudder_models();
/// Maneuver types: turning_circle, zigzag, spiral, reverse_spiral, pull_out, initial_turning,
/// stopping, schedule.
const Registry<Maneuver> &maneuver_types();

void register_builtin_hull_models(Registry<HullModel> &registry);
void register_builtin_open_water_models(Registry<OpenWaterModel> &registry);
void register_builtin_rudder_models(Registry<MmgRudder> &registry);
void register_builtin_maneuvers(Registry<Maneuver> &registry);

} // namespace vtank::maneuver
