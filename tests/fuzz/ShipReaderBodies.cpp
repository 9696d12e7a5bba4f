#include <cmath>

#include "common/scene/SceneError.hpp"
#include "common/ship/AccelerometerRecord.hpp"
#include "common/ship/MotionHistory.hpp"
#include "common/ship/RaoTable.hpp"
#include "tests/fuzz/FuzzBodies.hpp"
#include "tests/fuzz/TempInput.hpp"

namespace velos::fuzz {

namespace {

// What a synthesis asks of a table: every DOF over the frequencies and headings it covers.
void read_back(const ship::RaoTable& table) {
  const auto& w = table.omegas();
  const auto& h = table.headings_deg();
  if (w.empty() || h.empty()) return;
  for (int dof = 1; dof <= 6; ++dof)
    for (double heading : {h.front(), h.back(), 0.5 * (h.front() + h.back()), 90.0, 180.0, 370.0})
      if (table.covers_heading(heading))
        for (double omega : {0.0, w.front(), 0.5 * (w.front() + w.back()), w.back(), 1e9}) (void)table.at(dof, omega, heading);
}

}  // namespace

void motion_history(const std::uint8_t* data, std::size_t size) {
  try {
    const auto samples = ship::read_motion_history(write_input("motion.csv", data, size));
    (void)ship::motion_from_history(samples);
    const double span = samples.t.back() - samples.t.front();
    (void)ship::motion_from_history(samples, std::isfinite(span) ? span / 3.0 : 1.0);
  } catch (const scene::InputError&) {
  }
}

void rao_table(const std::uint8_t* data, std::size_t size) {
  try {
    read_back(ship::read_rao_csv(write_input("rao.csv", data, size)));
  } catch (const scene::InputError&) {
  }
}

void wamit4(const std::uint8_t* data, std::size_t size) {
  try {
    read_back(ship::read_wamit4(write_input("ship.4", data, size), 1.0));
  } catch (const scene::InputError&) {
  }
}

void accelerometer(const std::uint8_t* data, std::size_t size) {
  try {
    const auto record = ship::read_accelerometer(write_input("accelerometer.csv", data, size));
    (void)record.motion.at(0.5 * (record.motion.t_begin() + record.motion.t_end()));
  } catch (const scene::InputError&) {
  }
}

}  // namespace velos::fuzz
