#include "kdl_chain_model.h"

#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/segment.hpp>

namespace viscon::detail {

std::shared_ptr<const KdlChainModel> buildKdlChain(const std::array<DhLink, kArmJoints>& links,
                                                   const Pose& tool) {
  auto model = std::make_shared<KdlChainModel>();
  for (const DhLink& link : links) {
    // Segment pose = Rot_z(q) · tip, and tip = Frame::DH(a, α, d, offset) =
    // Rot_z(offset) Trans_z(d) Trans_x(a) Rot_x(α): together the standard DH A_i(q). The
    // offset goes into the tip, not the joint: KDL's Segment re-expresses its tip relative
    // to the joint's pose at q = 0, which would cancel a joint offset.
    model->chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                         KDL::Frame::DH(link.a, link.alpha, link.d, link.offset)));
  }
  const KDL::Rotation r(tool.rotation(0, 0), tool.rotation(0, 1), tool.rotation(0, 2),
                        tool.rotation(1, 0), tool.rotation(1, 1), tool.rotation(1, 2),
                        tool.rotation(2, 0), tool.rotation(2, 1), tool.rotation(2, 2));
  const KDL::Vector p(tool.position.x(), tool.position.y(), tool.position.z());
  model->chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame(r, p)));
  return model;
}

}  // namespace viscon::detail
