#pragma once
// The plant's integration schemes (plant_step).
namespace mrm {

enum class Integrator { rk4, semi_implicit_euler };

}  // namespace mrm
