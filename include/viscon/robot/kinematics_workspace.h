// Mutable scratch for the kinematics of one DhChain (the "Data" of a Model/Data split).
#pragma once

#include <memory>

namespace viscon {

class DhChain;

/// Scratch memory for DhChain's kinematics calls: every buffer those calls need is
/// allocated here, once, so that forward kinematics and Jacobians on a built workspace do
/// not touch the heap. Build one per chain and per thread; a workspace may only be used
/// with the chain it was built for (or a copy of that chain), otherwise the call throws
/// InputError. Move-only; the chain's model is kept alive by the workspace.
class KinematicsWorkspace {
 public:
  /// Allocates the scratch for `chain`.
  explicit KinematicsWorkspace(const DhChain& chain);
  ~KinematicsWorkspace();
  KinematicsWorkspace(KinematicsWorkspace&&) noexcept;
  KinematicsWorkspace& operator=(KinematicsWorkspace&&) noexcept;
  KinematicsWorkspace(const KinematicsWorkspace&) = delete;
  KinematicsWorkspace& operator=(const KinematicsWorkspace&) = delete;

 private:
  friend class DhChain;
  struct Impl;  // defined in src/robot/kdl_chain_model.h; holds the KDL solvers
  std::unique_ptr<Impl> impl_;
};

}  // namespace viscon
