// The CVODE integrator of an unconstrained generated model: Simulator<models::BicycleRelax>
// integrates OdeSystem<models::BicycleRelax>, built from its parameter vector.
#pragma once

#include "bikedyn/core/ode_system.hpp"
#include "bikedyn/integrate/cvode_integrator.hpp"

namespace bikedyn {

template <class Model>
using Simulator = CvodeIntegrator<OdeSystem<Model>>;

}  // namespace bikedyn
