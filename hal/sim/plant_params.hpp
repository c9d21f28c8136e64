#pragma once
// Everything that describes one simulated valve-controlled actuator channel: the contents of a
// config/rigs/*.yaml plant file.

#include "rig/config.hpp"
#include "sim/cylinder.hpp"
#include "sim/mechanics.hpp"
#include "sim/valve.hpp"

namespace rig::sim {

struct PlantParams {
  double supply_Pa = 0.0;    // absolute, at the valve's P port (a stiff supply: pump + accumulator)
  double return_Pa = 1.0e5;  // absolute, at the valve's T port
  ValveParams valve;
  CylinderParams cylinder;
  MechanicsParams mechanics;
};

// Reads a plant map: supply_Pa, return_Pa, valve {...}, cylinder {...}, mechanics {...}
// (see read_valve, read_cylinder, read_mechanics). Fills derived defaults (end stops) and calls
// r.done().
PlantParams read_plant(config::Reader& r);

// The stiffest spring acting on the piston at x = 0: oil columns plus specimen, N/m.
double total_stiffness(const PlantParams& p) noexcept;
// Hydraulic natural frequency sqrt((k_h + k_specimen) / m) at x = 0, rad/s.
double natural_frequency_radps(const PlantParams& p) noexcept;
// Largest fixed RK4 step that resolves the fastest modes: 0.05 rad per step on the fastest
// oscillatory mode (hydraulic, spool, end stop) and 0.5 on the fastest real one (orifice and
// relief conductance into the smallest chamber, smoothed friction, dampers).
double suggested_step_s(const PlantParams& p) noexcept;

}  // namespace rig::sim
