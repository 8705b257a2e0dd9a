#pragma once
// A fault or a recovery as a process sees it, before it becomes a health_t on HEALTH
// (lcmtypes/health.lcm): the logic of the simulator and of the coordinator produce these, their
// nodes publish them.

#include <string>

namespace concord::control {

/// What happened (the values of health_t's KIND_* constants).
enum class HealthKind {
  kPeerSilent = 1,    ///< a peer stopped answering (subject: its name)
  kPeerBack = 2,      ///< it answers again
  kFallback = 3,      ///< a tick commanded without a peer's answer (from its last plan)
  kSafeStop = 4,      ///< the safe stop began (detail: why)
  kDropped = 5,       ///< messages dropped on a channel (subject; detail: counts)
  kFloorContact = 6,  ///< the set of geoms other than the feet on the floor changed
  kFall = 7,          ///< the robot fell
  kLate = 8,          ///< ticks longer than the control period (realtime; detail: how many)
};

struct HealthEvent {
  HealthKind kind = HealthKind::kPeerSilent;
  std::string subject;  ///< what it concerns: a process, a channel, the geoms
  std::string detail;   ///< one line for a person
};

}  // namespace concord::control
