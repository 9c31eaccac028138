#include <demir/distributed/control_codec.hpp>

namespace demir::distributed {

std::string encode(const control::Frame& frame) {
  control::Frame f = frame;
  f.set_version(kControlVersion);
  return f.SerializeAsString();
}

DecodedFrame decode(std::string_view bytes, std::size_t max_bytes) {
  DecodedFrame d;
  if (bytes.size() > max_bytes) {
    d.error = "oversized control frame (" + std::to_string(bytes.size()) + " bytes > " + std::to_string(max_bytes) + ")";
    return d;
  }
  control::Frame f;
  if (!f.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    d.error = "not a control frame (protobuf refused it)";
    return d;
  }
  if (f.version() != kControlVersion) {
    d.error = "control protocol version " + std::to_string(f.version()) + " (this build speaks " +
              std::to_string(kControlVersion) + ")";
    return d;
  }
  if (f.body_case() == control::Frame::BODY_NOT_SET) {
    d.error = "control frame without a body";
    return d;
  }
  d.frame = std::move(f);
  return d;
}

void to_proto(const Pose2& in, control::Pose& out) {
  out.set_x(in.position.x());
  out.set_y(in.position.y());
  out.set_heading(in.heading);
}

Pose2 from_proto(const control::Pose& in) { return Pose2{Vec2(in.x(), in.y()), in.heading()}; }

void to_proto(const RobotState& in, control::RobotState& out) {
  to_proto(in.pose, *out.mutable_pose());
  out.set_linear(in.linear);
  out.set_angular(in.angular);
  for (double p : in.proximity) out.add_proximity(p);
  for (double a : in.proximity_angles) out.add_proximity_angles(a);
  out.set_held(in.held);
  for (const auto& d : in.seen) {
    auto* s = out.add_seen();
    s->set_object(d.object);
    s->set_kind(d.kind);
    to_proto(d.pose, *s->mutable_pose());
  }
  out.set_alive(in.alive);
}

RobotState from_proto(const control::RobotState& in) {
  RobotState s;
  s.pose = from_proto(in.pose());
  s.linear = in.linear();
  s.angular = in.angular();
  s.proximity.assign(in.proximity().begin(), in.proximity().end());
  s.proximity_angles.assign(in.proximity_angles().begin(), in.proximity_angles().end());
  s.held = in.held();
  for (const auto& d : in.seen()) s.seen.push_back(Detection{d.object(), d.kind(), from_proto(d.pose())});
  s.alive = in.alive();
  return s;
}

void to_proto(const RobotCommand& in, control::RobotCommand& out) {
  out.set_linear(in.linear);
  out.set_angular(in.angular);
  out.set_grip(static_cast<int>(in.grip));
  out.set_grip_object(in.grip_object);
}

RobotCommand from_proto(const control::RobotCommand& in) {
  RobotCommand c;
  c.linear = in.linear();
  c.angular = in.angular();
  // An unknown grip value from a peer is no grip, not undefined behaviour.
  c.grip = in.grip() == 1 ? RobotCommand::Grip::grip : in.grip() == 2 ? RobotCommand::Grip::release : RobotCommand::Grip::none;
  c.grip_object = in.grip_object();
  return c;
}

void to_proto(const agent::Event& in, control::Event& out) {
  out.set_t(in.t);
  out.set_type(in.type);
  out.set_task(in.task);
  for (const auto& r : in.robots) out.add_robots(r);
  if (in.cost) out.set_cost(*in.cost);
  if (in.reqno) out.set_reqno(*in.reqno);
  if (in.previous) out.set_previous(*in.previous);
  out.set_auctioneer(in.auctioneer);
  out.set_reason(in.reason);
  out.set_for_task(in.for_task);
  out.set_by(in.by);
  if (in.achieved) out.set_achieved(*in.achieved);
}

agent::Event from_proto(const control::Event& in) {
  agent::Event e;
  e.t = in.t();
  e.type = in.type();
  e.task = in.task();
  e.robots.assign(in.robots().begin(), in.robots().end());
  if (in.has_cost()) e.cost = in.cost();
  if (in.has_reqno()) e.reqno = in.reqno();
  if (in.has_previous()) e.previous = in.previous();
  e.auctioneer = in.auctioneer();
  e.reason = in.reason();
  e.for_task = in.for_task();
  e.by = in.by();
  if (in.has_achieved()) e.achieved = in.achieved();
  return e;
}

}  // namespace demir::distributed
