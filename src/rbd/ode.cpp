/// Explicit instantiations of the type-erased ODE steppers (contract A) on Eigen::VectorXd,
/// so that users of OdeFunction<VectorXd> do not recompile them.
#include "vtank/rbd/ode.hpp"

namespace vtank::rbd {
template class DormandPrince54<Eigen::VectorXd>;
template class RungeKutta4<Eigen::VectorXd>;
} // namespace vtank::rbd
