#include "viscon/robot/kinematics_workspace.h"

#include "kdl_chain_model.h"
#include "viscon/robot/dh_chain.h"

namespace viscon {

KinematicsWorkspace::Impl::Impl(std::shared_ptr<const detail::KdlChainModel> m)
    : model(std::move(m)),
      fk(model->chain),
      jac_solver(model->chain),
      q(model->chain.getNrOfJoints()),
      jac(model->chain.getNrOfJoints()) {}

KinematicsWorkspace::KinematicsWorkspace(const DhChain& chain)
    : impl_(std::make_unique<Impl>(chain.model_)) {}

KinematicsWorkspace::~KinematicsWorkspace() = default;
KinematicsWorkspace::KinematicsWorkspace(KinematicsWorkspace&&) noexcept = default;
KinematicsWorkspace& KinematicsWorkspace::operator=(KinematicsWorkspace&&) noexcept = default;

}  // namespace viscon
