#include "stuntman/capture/motion_clip.hpp"

namespace stuntman::capture {

void MotionRecorder::sample(const World& world) {
  if (!started_) {
    for (const auto& s : world.systems()) {
      const ModelDescription* m = s->model();
      if (!m || m->bodies.empty() || s->bodies.size() != m->bodies.size()) continue;
      systems_.push_back(s.get());
      MotionClip c;
      c.systemName = s->name();
      c.model = m;
      clips_.push_back(std::move(c));
    }
    started_ = true;
  }
  for (size_t k = 0; k < systems_.size(); ++k) {
    const System& s = *systems_[k];
    const ModelDescription& m = *clips_[k].model;
    MotionClip& c = clips_[k];
    c.times.push_back(world.time());
    std::vector<BodyPose> poses(s.bodies.size());
    double mass = 0.0;
    Vec3 com = Vec3::Zero(), comVelocity = Vec3::Zero();
    for (size_t b = 0; b < s.bodies.size(); ++b) {
      poses[b].rotation = Quat(s.bodies[b].R).normalized();
      poses[b].position = s.bodies[b].p;
      const Vec3 cb = s.bodies[b].toWorld(m.bodies[b].com);
      mass += m.bodies[b].mass;
      com += m.bodies[b].mass * cb;
      comVelocity += m.bodies[b].mass * s.bodies[b].pointVelocity(cb);
    }
    c.poses.push_back(std::move(poses));
    c.com.push_back(mass > 0 ? Vec3(com / mass) : com);
    c.comVelocity.push_back(mass > 0 ? Vec3(comVelocity / mass) : comVelocity);
    c.q.push_back(s.q);
    c.v.push_back(s.v);
    double force = 0.0;
    int count = 0;
    for (const ContactRecord& r : world.contacts())
      if (r.system == &s) {
        force += r.force.norm();
        ++count;
      }
    c.contactForce.push_back(force);
    c.contactCount.push_back(count);
  }
}

}  // namespace stuntman::capture
