// OdeEngine's body description and poses for replays (sim/engine.hpp).
// Shapes are read from the bodies' geoms, so they follow the robot model.
#include <string>

#include "sim/ode/ode_engine.hpp"

namespace quadevo {

std::vector<BodyShape> OdeEngine::describe_bodies() const {
  std::vector<BodyShape> out;
  out.reserve(bodies_.size());
  for (dBodyID b : bodies_) {
    BodyShape s;
    s.name = "body";
    if (b == torso_) s.name = "torso";
    for (int leg = 0; leg < kLegs; ++leg) {
      const Leg& L = legs_[static_cast<std::size_t>(leg)];
      const std::string prefix = std::string(leg_name(leg)) + ".";
      if (b == L.thigh) s.name = prefix + "thigh";
      if (b == L.shank) s.name = prefix + "shank";
      if (b == L.foot) s.name = prefix + "foot";
    }
    // Geoms sit at their body's frame (no offsets in build_robot()).
    dGeomID g = dBodyGetFirstGeom(b);
    if (g && dGeomGetClass(g) == dCapsuleClass) {
      dReal radius = 0.0, length = 0.0;
      dGeomCapsuleGetParams(g, &radius, &length);
      s.kind = BodyShape::kCapsule;
      s.size = {radius, length, 0.0};
    } else if (g && dGeomGetClass(g) == dBoxClass) {
      dVector3 l;
      dGeomBoxGetLengths(g, l);
      s.kind = BodyShape::kBox;
      s.size = {l[0], l[1], l[2]};
    } else {
      s.kind = BodyShape::kBox;  // a shape the viewer does not know: a small marker
      s.size = {0.02, 0.02, 0.02};
    }
    out.push_back(std::move(s));
  }
  return out;
}

void OdeEngine::read_body_poses(std::vector<BodyPose>& out) const {
  out.resize(bodies_.size());
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const dReal* p = dBodyGetPosition(bodies_[i]);
    const dReal* q = dBodyGetQuaternion(bodies_[i]);
    out[i].position = {p[0], p[1], p[2]};
    out[i].quaternion = {q[0], q[1], q[2], q[3]};
  }
}

}  // namespace quadevo
